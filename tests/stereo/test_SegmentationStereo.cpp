// Segmentation stereo: a rendered two-plane pair (ground + wall, known planes), clustering and
// support, the bad inputs of issue 4 part 5, parameters and the factory.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cmath>

#include "SegmentationStereoSteps.h"
#include "SsTestScene.h"
#include "lsm/core/Params.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/SegmentationStereo.h"

namespace lsm::stereo
{
namespace
{
std::unique_ptr<SegmentationStereo> makeSS(SegmentationStereo::Parameters p = {}, int num_disparities = 48)
{
	CorrelationStereo::Parameters cp;
	cp.num_disparities = num_disparities;
	cp.min_texture = 1.0;
	return std::make_unique<SegmentationStereo>(p, std::make_unique<CorrelationStereo>(CorrelationStereo::Matcher::SGBM, cp));
}

bool allFinite(const cv::Mat& d)
{
	for (int r = 0; r < d.rows; ++r)
		for (int c = 0; c < d.cols; ++c)
			if (!std::isfinite(d.at<float>(r, c))) return false;
	return true;
}
}  // namespace

TEST(SegmentationStereo, TwoKnownPlanesWorldModel)
{
	const auto sc = testdata::renderTwoPlaneScene();
	auto ss = makeSS();
	ss->setRig(sc.rig);
	cv::Mat d;
	ss->compute(sc.left, sc.right, d);
	ASSERT_EQ(d.type(), CV_32FC1);
	ASSERT_TRUE(allFinite(d));
	// the plane set holds the ground (z = 0) and the wall (x = 4: n = (1, 0, 0), w = -4)
	int ground = 0;
	const SegmentationStereo::Candidate* best_wall = nullptr;
	const auto& set = ss->planeSet();
	for (const auto& c : set)
	{
		if (c.kind == PlaneKind::Horizontal && std::abs(c.world->heightM()) < 0.025) ++ground;
		if (c.kind == PlaneKind::Vertical && c.world->nx > 0.99 && std::abs(c.world->w + 4) < 0.2 && (!best_wall || c.support > best_wall->support)) best_wall = &c;
	}
	EXPECT_EQ(ground, 1) << "clustering keeps one plane near z = 0";
	ASSERT_TRUE(best_wall);
	EXPECT_NEAR(best_wall->world->nx, 1.0, 2e-3);
	EXPECT_NEAR(best_wall->world->w, -4.0, 0.1);  // within the clustering distance (0.1 m ~ 0.2 px at 4 m)
	// the segment covering the wall's centre pixel took a vertical plane of the wall
	const int centre_seg = ss->segmentLabels().at<int>(40, 200);
	ASSERT_EQ(sc.gt_kind.at<uint8_t>(40, 200), 2);
	const auto& sp = ss->segmentPlanes()[centre_seg];
	ASSERT_EQ(sp.kind, PlaneKind::Vertical);
	EXPECT_GT(sp.world->nx, std::cos(5 * M_PI / 180));	// within the clustering angle
	EXPECT_NEAR(sp.world->w, -4.0, 0.1);
	// clustering: no two kept planes are similar (height 5 cm; angle 5 deg and distance 10 cm)
	const double cos5 = std::cos(5 * M_PI / 180);
	for (size_t i = 0; i < set.size(); ++i)
		for (size_t j = i + 1; j < set.size(); ++j)
		{
			const auto &a = *set[i].world, &b = *set[j].world;
			if (set[i].kind != set[j].kind) continue;
			if (set[i].kind == PlaneKind::Horizontal)
			{
				EXPECT_GT(std::abs(a.w - b.w), 0.05);
			}
			if (set[i].kind == PlaneKind::Vertical)
			{
				EXPECT_FALSE(a.nx * b.nx + a.ny * b.ny >= cos5 && std::abs(a.w - b.w) <= 0.1);
			}
		}
	// per pixel: disparity within 1 px and the right kind (columns left of the match range excluded)
	long n = 0, good = 0, kind_ok = 0;
	for (int r = 0; r < d.rows; ++r)
		for (int c = 48; c < d.cols; ++c)
		{
			++n;
			good += std::abs(d.at<float>(r, c) - sc.gt_px.at<float>(r, c)) <= 1.0f;
			kind_ok += ss->planeKindMask().at<uint8_t>(r, c) == sc.gt_kind.at<uint8_t>(r, c);
		}
	std::printf("[ measured ] two-plane scene: %.1f %% within 1 px, %.1f %% right kind, %zu planes\n", 100.0 * good / n, 100.0 * kind_ok / n,
				ss->planeSet().size());
	EXPECT_GT(good, 0.95 * n);
	EXPECT_GT(kind_ok, 0.95 * n);
	ASSERT_EQ(ss->segmentLabels().size(), d.size());
	EXPECT_EQ(ss->segmentPlanes().size(), static_cast<size_t>(ss->lastTimes().segments));
}

TEST(SegmentationStereo, ViewAngleGateDropsVerticalPlanesSeenAtGrazingAngles)
{
	const auto sc = testdata::renderTwoPlaneScene();
	auto ss0 = makeSS();
	ss0->setRig(sc.rig);
	cv::Mat d;
	ss0->compute(sc.left, sc.right, d);
	const int seg = ss0->segmentLabels().at<int>(40, 200);	// a wall segment (x = 4, normal (1, 0, 0))
	ASSERT_EQ(ss0->segmentPlanes()[seg].kind, PlaneKind::Vertical);
	// The angle between the line of sight to the segment's centroid and the wall, by hand: the ray
	// R_robot_cam ((c - cx) / fx, (r - cy) / fy, 1) against the segment's wall plane normal.
	double sc_sum = 0, sr_sum = 0;
	long n = 0;
	for (int r = 0; r < d.rows; ++r)
		for (int c = 0; c < d.cols; ++c)
			if (ss0->segmentLabels().at<int>(r, c) == seg) sc_sum += c, sr_sum += r, ++n;
	const double cc = sc_sum / n, rr = sr_sum / n;
	const auto R = sc.rig.T_robot_cam.getRotationMatrix();
	const double v[3] = {(cc - sc.rig.cx) / sc.rig.fx, (rr - sc.rig.cy) / sc.rig.fy, 1.0};
	double g[3];
	for (int i = 0; i < 3; ++i) g[i] = R(i, 0) * v[0] + R(i, 1) * v[1] + R(i, 2) * v[2];
	const auto& w = *ss0->segmentPlanes()[seg].world;	// the fitted wall plane (within 5 deg of the true one)
	const double angle_deg = std::asin(std::abs(w.nx * g[0] + w.ny * g[1] + w.nz * g[2]) / std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2])) * 180 / M_PI;
	std::printf("[ measured ] wall segment seen at %.1f deg from its plane\n", angle_deg);
	ASSERT_GT(angle_deg, 10.0);
	ASSERT_LT(angle_deg, 88.0);  // gate + 2 must stay within [0, 90]
	for (const double gate : {angle_deg - 2.0, angle_deg + 2.0})
	{
		SegmentationStereo::Parameters p;
		p.min_view_angle_deg = gate;
		auto ss = makeSS(p);
		ss->setRig(sc.rig);
		ss->compute(sc.left, sc.right, d);
		const int s2 = ss->segmentLabels().at<int>(40, 200);
		const bool kept = ss->segmentPlanes()[s2].kind == PlaneKind::Vertical;
		EXPECT_EQ(kept, gate < angle_deg) << "gate " << gate;
		if (!kept) { EXPECT_EQ(d.at<float>(40, 200), kInvalidDisparity); }
		// the ground (horizontal planes) is never gated
		EXPECT_EQ(ss->planeKindMask().at<uint8_t>(d.rows - 10, d.cols / 2), static_cast<uint8_t>(PlaneKind::Horizontal));
	}
}

namespace
{
/** Step 3 on one synthetic segment: `seg` (CV_8U mask) carries the disparities of `plane` plus a
 * fixed +-noise_px pattern; returns the fitted candidate of that segment. */
SegmentationStereo::Candidate fitOneSegment(const StereoRig& rig, const cv::Mat& seg, const WorldPlane& plane, double noise_px, double graze_deg)
{
	const PlaneBasis basis(rig);
	const auto dp = basis.toDisparity(plane);
	EXPECT_TRUE(dp.has_value());
	cv::Mat labels(seg.size(), CV_32S), disp(seg.size(), CV_32F, cv::Scalar(-1));
	uint32_t state = 12345;
	for (int r = 0; r < seg.rows; ++r)
		for (int c = 0; c < seg.cols; ++c)
		{
			labels.at<int>(r, c) = seg.at<uint8_t>(r, c) ? 1 : 0;
			if (!seg.at<uint8_t>(r, c)) continue;
			state = state * 1664525u + 1013904223u;	 // fixed pseudo-random noise in [-noise, noise]
			const double u = (state >> 8) / double(1 << 24) * 2 - 1;
			disp.at<float>(r, c) = static_cast<float>(dp->at(c, r) + noise_px * u);
		}
	ss::SegmentTable t;
	ss::buildSegmentTable(labels, 2, t);
	SegmentationStereo::Parameters p;
	p.fit_facing_graze_deg = graze_deg;
	return ss::fitSegmentPlanes(t, disp, basis, p)[1];
}

/** Angle [deg] between the horizontal normals of two vertical planes (orientation only). */
double normalAngleDeg(const WorldPlane& a, double nx, double ny)
{
	return std::acos(std::min(1.0, std::abs(a.nx * nx + a.ny * ny) / std::hypot(a.nx, a.ny) / std::hypot(nx, ny))) * 180 / M_PI;
}
}  // namespace

TEST(SegmentationStereo, ThinSegmentGetsThePlaneFacingTheCamera)
{
	const auto rig = testdata::renderTwoPlaneScene().rig;  // 320 x 240, 1 m high, pitched 15 deg down
	// A post 4 m ahead, 2 px wide in the image: a facing plane at depth 4 m plus +-0.4 px noise. Its
	// disparity barely changes across 2 columns, so the free vertical fit's orientation is noise.
	cv::Mat seg(rig.height, rig.width, CV_8U, cv::Scalar(0));
	seg(cv::Rect(160, 30, 2, 150)).setTo(1);
	// line of sight: the robot-frame ray of column 160.5 (rows do not change its horizontal direction
	// for a camera pitched about the robot's y axis)
	const double lat = -(160.5 - rig.cx) / rig.fx;	// robot y per unit forward
	const double nx = 1 / std::hypot(1.0, lat), ny = lat / std::hypot(1.0, lat);
	WorldPlane facing;
	facing.kind = PlaneKind::Vertical;
	facing.nx = nx, facing.ny = ny, facing.w = -4.0 * nx;  // through (4, 4 lat, .)
	const auto off = fitOneSegment(rig, seg, facing, 0.4, 0);
	const auto on = fitOneSegment(rig, seg, facing, 0.4, 30);
	ASSERT_EQ(on.kind, PlaneKind::Vertical);
	ASSERT_TRUE(on.world);
	const double on_deg = normalAngleDeg(*on.world, nx, ny);
	std::printf("[ measured ] 2 px post: free fit %.1f deg off facing (%s), with the facing test %.2f deg\n",
				off.world && off.kind == PlaneKind::Vertical ? normalAngleDeg(*off.world, nx, ny) : -1.0, off.kind == PlaneKind::Vertical ? "vertical" : "not vertical", on_deg);
	EXPECT_LT(on_deg, 0.5);
	EXPECT_NEAR(-on.world->w, 4.0 * nx, 0.2);  // depth kept: 4 m (0.2 m ~ 0.4 px at 4 m)
	ASSERT_TRUE(off.world);
	EXPECT_GT(normalAngleDeg(*off.world, nx, ny), 30.0) << "the failure the test guards against: the free fit turned towards the ray";
}

TEST(SegmentationStereo, WideGrazingWallKeepsItsOrientation)
{
	const auto rig = testdata::renderTwoPlaneScene().rig;
	// A wall along the robot's path, 1.5 m to its left (y = 1.5, normal (0, 1)), over the left third of
	// the image: seen at 10-29 deg, below the 30 deg test, but wide, so the facing plane fits it badly.
	cv::Mat seg(rig.height, rig.width, CV_8U, cv::Scalar(0));
	seg(cv::Rect(0, 20, 100, 80)).setTo(1);
	WorldPlane wall;
	wall.kind = PlaneKind::Vertical;
	wall.nx = 0, wall.ny = 1, wall.w = -1.5;
	const auto on = fitOneSegment(rig, seg, wall, 0.3, 30);
	ASSERT_EQ(on.kind, PlaneKind::Vertical);
	ASSERT_TRUE(on.world);
	const double deg = normalAngleDeg(*on.world, 0, 1);
	std::printf("[ measured ] grazing wall: normal %.2f deg off the truth with the facing test on\n", deg);
	EXPECT_LT(deg, 2.0);
	EXPECT_NEAR(std::abs(on.world->w), 1.5, 0.05);
}

TEST(SegmentationStereo, SupportPrefersTheTruePlane)
{
	const auto sc = testdata::renderTwoPlaneScene();
	const PlaneBasis basis(sc.rig);
	ss::CostModel cost;
	cost.width = sc.rig.width;
	cost.max_disparity = 64;
	WorldPlane g0{PlaneKind::Horizontal, 0, 0, 1, 0.0}, g1{PlaneKind::Horizontal, 0, 0, 1, -0.1}, wall{PlaneKind::Vertical, 1, 0, 0, -4}, wall2{PlaneKind::Vertical, 1, 0, 0, -3.6};
	auto support = [&](const WorldPlane& w) { return ss::planeSupport(*basis.toDisparity(w), sc.left, sc.right, cost, 10, 2); };
	std::printf("[ measured ] support ground %d, 0.1 m up %d, wall %d, wall 0.4 m nearer %d\n", support(g0), support(g1), support(wall), support(wall2));
	EXPECT_GT(support(g0), 2 * support(g1));
	EXPECT_GT(support(wall), 2 * support(wall2));
	// clustering: planes 3 cm apart join, 10 cm apart do not; walls 2 deg apart join
	std::vector<SegmentationStereo::Candidate> c(4);
	const double a = 2 * M_PI / 180;
	c[0].kind = c[1].kind = c[2].kind = PlaneKind::Horizontal;
	c[0].world = g0;
	c[1].world = WorldPlane{PlaneKind::Horizontal, 0, 0, 1, -0.03};
	c[2].world = g1;
	c[3].kind = PlaneKind::Vertical;
	c[3].world = wall;
	c[0].support = 100;	 // the best plane leads its cluster
	c[1].support = 90;
	const auto clusters = ss::clusterPlanes(c, SegmentationStereo::Parameters());
	ASSERT_EQ(clusters.size(), 3u);
	EXPECT_EQ(clusters[0], (std::vector<int>{0, 1}));
	c.push_back(c[3]);
	c.back().world = WorldPlane{PlaneKind::Vertical, std::cos(a), std::sin(a), 0, -4.02};
	EXPECT_EQ(ss::clusterPlanes(c, SegmentationStereo::Parameters()).size(), 3u);
}

TEST(SegmentationStereo, BlankImagesGiveNoEstimate)
{
	const auto sc = testdata::renderTwoPlaneScene(160, 120, true);
	for (const std::string model : {"world", "disparity"})
	{
		SegmentationStereo::Parameters p;
		p.plane_model = model;
		auto ss = makeSS(p, 32);
		ss->setRig(sc.rig);
		cv::Mat d;
		ss->compute(sc.left, sc.right, d);
		EXPECT_EQ(cv::countNonZero(d >= 0), 0) << model;
		EXPECT_EQ(cv::countNonZero(ss->planeKindMask()), 0);
		for (const auto& sp : ss->segmentPlanes()) EXPECT_EQ(sp.kind, PlaneKind::None);
		EXPECT_TRUE(allFinite(d));
	}
}

TEST(SegmentationStereo, SegmentWithoutDisparityTakesItsNeighboursPlane)
{
	// fronto-parallel textured plane at 9 px with a uniform (texture-free) patch: the patch gets no
	// initial disparity; the energy gives it the surrounding plane
	const cv::Mat tex = testdata::randomTexture(260, 120, 1.0, 40, 3);
	auto pair = testdata::shiftedPair(tex, 240, 9);
	pair.left(cv::Rect(100, 40, 40, 40)).setTo(200);
	pair.right(cv::Rect(91, 40, 40, 40)).setTo(200);
	SegmentationStereo::Parameters p;
	p.plane_model = "disparity";
	auto ss = makeSS(p, 32);
	cv::Mat d;
	ss->compute(testdata::bgr(pair.left), testdata::bgr(pair.right), d);
	EXPECT_LT(cv::countNonZero(ss->initialDisparity()(cv::Rect(110, 50, 20, 20)) >= 0), 40);
	const auto st = testdata::roiStats(d, cv::Rect(105, 45, 30, 30), 9.0, 1.0);
	EXPECT_GT(st.correct, 0.95);
	EXPECT_GT(testdata::roiStats(d, cv::Rect(40, 10, 190, 100), 9.0, 1.0).correct, 0.95);
	EXPECT_TRUE(allFinite(d));
	// with min_valid_fraction the patch's segment has no estimate instead
	p.min_valid_fraction = 0.5;
	auto ss2 = makeSS(p, 32);
	ss2->compute(testdata::bgr(pair.left), testdata::bgr(pair.right), d);
	EXPECT_EQ(cv::countNonZero(d(cv::Rect(110, 50, 20, 20)) >= 0), 0);
	EXPECT_EQ(ss2->segmentPlanes()[ss2->segmentLabels().at<int>(60, 120)].kind, PlaneKind::None);
	EXPECT_GT(testdata::roiStats(d, cv::Rect(40, 10, 50, 100), 9.0, 1.0).correct, 0.95);
}

TEST(SegmentationStereo, CandidateSetCollapsingToOnePlane)
{
	const cv::Mat tex = testdata::randomTexture(260, 100, 1.0, 40, 4);
	const auto pair = testdata::shiftedPair(tex, 240, 6);
	SegmentationStereo::Parameters p;
	p.plane_model = "disparity";
	p.fronto_step_px = 0;
	p.cluster_disparity_px = 64;
	p.cluster_slope = 10;
	auto ss = makeSS(p, 16);
	cv::Mat d;
	ss->compute(testdata::bgr(pair.left), testdata::bgr(pair.right), d);
	ASSERT_EQ(ss->planeSet().size(), 1u);
	EXPECT_GT(testdata::roiStats(d, cv::Rect(0, 0, 240, 100), 6.0, 0.5).correct, 0.99);
	EXPECT_EQ(ss->lastTimes().expansion_moves, 0);
}

TEST(SegmentationStereo, BoundaryRefinementGivesAStraddledStripItsOwnPlane)
{
	// A reddish textured square at disparity 12 over a bluish textured background at 4. The hand-made
	// segmentation lets the square's segment run 2 px past its right edge into the background
	// (visible in both views there). Refinement within 2 px hands those columns back to the
	// background's plane; the square keeps its own up to its edge; with band 0 nothing moves.
	constexpr int W = 96, H = 64, c0 = 30, c1 = 60, r0 = 16, r1 = 48, strip = 2;
	const cv::Mat fg = testdata::randomTexture(W + 16, H, 1.0, 30, 3), bg = testdata::randomTexture(W + 16, H, 1.0, 30, 4);
	auto paint = [](uint8_t v, bool red) { return red ? cv::Vec3b(60, 80, v) : cv::Vec3b(v, 90, 50); };
	cv::Mat left(H, W, CV_8UC3), right(H, W, CV_8UC3), labels(H, W, CV_32SC1);
	for (int r = 0; r < H; ++r)
		for (int c = 0; c < W; ++c)
		{
			const bool rows = r >= r0 && r < r1;
			const bool in_fg = rows && c >= c0 && c < c1;
			left.at<cv::Vec3b>(r, c) = in_fg ? paint(fg.at<uint8_t>(r, c), true) : paint(bg.at<uint8_t>(r, c), false);
			// right column x sees the square where x + 12 lies on it, else the background at x + 4
			const bool fg_right = rows && c + 12 >= c0 && c + 12 < c1;
			right.at<cv::Vec3b>(r, c) = fg_right ? paint(fg.at<uint8_t>(r, c + 12), true) : paint(bg.at<uint8_t>(r, c + 4), false);
			labels.at<int>(r, c) = rows && c >= c0 && c < c1 + strip ? 1 : 0;
		}
	std::vector<SegmentationStereo::SegmentPlane> planes(2);
	planes[0].kind = planes[1].kind = PlaneKind::General;
	planes[0].disparity.e = 4;
	planes[1].disparity.e = 12;
	ss::CostModel cost;
	cost.width = W;
	cost.max_disparity = 32;
	const cv::Mat initial(H, W, CV_32FC1, cv::Scalar(-1));	// no initial term
	cv::Mat source;
	ss::refineBoundaries(labels, planes, left, right, initial, cost, 0, 6, 2, 40, source);
	EXPECT_EQ(cv::countNonZero(source != labels), 0);
	ss::refineBoundaries(labels, planes, left, right, initial, cost, strip, 6, 2, 40, source);
	int strip_fixed = 0, square_kept = 0;
	for (int r = r0; r < r1; ++r)
	{
		for (int c = c1; c < c1 + strip; ++c) strip_fixed += source.at<int>(r, c) == 0;
		for (int c = c1 - strip; c < c1; ++c) square_kept += source.at<int>(r, c) == 1;
	}
	EXPECT_EQ(strip_fixed, strip * (r1 - r0));
	EXPECT_EQ(square_kept, strip * (r1 - r0));
	// pixels far from any boundary never move
	EXPECT_EQ(source.at<int>(32, 45), 1);
	EXPECT_EQ(source.at<int>(5, 5), 0);
	// a segment without a plane neither gives nor takes one
	planes[0].kind = PlaneKind::None;
	ss::refineBoundaries(labels, planes, left, right, initial, cost, strip, 6, 2, 40, source);
	EXPECT_EQ(cv::countNonZero(source != labels), 0);
}

TEST(SegmentationStereo, ContractViolations)
{
	const auto sc = testdata::renderTwoPlaneScene(160, 120);
	auto ss = makeSS();
	cv::Mat d;
	EXPECT_THROW(ss->compute(sc.left, sc.right, d), std::invalid_argument);  // world model without rig
	auto rig = sc.rig;
	rig.width = 320;
	ss->setRig(rig);
	EXPECT_THROW(ss->compute(sc.left, sc.right, d), std::invalid_argument);  // rig of another size
	EXPECT_THROW(ss->compute(sc.left, cv::Mat(), d), std::invalid_argument);
	StereoRig bad;
	EXPECT_THROW(ss->setRig(bad), std::invalid_argument);
}

TEST(SegmentationStereo, ParametersAndFactory)
{
	mrpt::config::CConfigFileMemory cfg;
	cfg.write("stereo_ss", "method", "ss");
	cfg.write("stereo_ss", "plane_model", "disparity");
	cfg.write("stereo_ss", "seg_k", 80);
	cfg.write("stereo_cs", "num_disparities", 32);
	auto alg = createDisparityAlgorithm(cfg, "stereo_ss");
	EXPECT_EQ(alg->name(), "ss");
	EXPECT_EQ(alg->maxDisparityPx(), 31);
	EXPECT_EQ(dynamic_cast<SegmentationStereo&>(*alg).parameters().seg_k, 80);
	// the shipped example is complete and holds the defaults
	mrpt::config::CConfigFile shipped(std::string(LSM_SOURCE_DIR) + "/config/stereo-ss.ini");
	SegmentationStereo::Parameters from_file;
	from_file.loadFromConfigFile(shipped, "stereo_ss");
	const SegmentationStereo::Parameters defaults;
	EXPECT_EQ(from_file.seg_k, defaults.seg_k);
	EXPECT_EQ(from_file.support_step_px, defaults.support_step_px);
	EXPECT_EQ(from_file.label_rings, defaults.label_rings);
	EXPECT_EQ(from_file.initial_weight, defaults.initial_weight);
	EXPECT_EQ(from_file.plane_model, "world");
	EXPECT_EQ(createDisparityAlgorithm(shipped, "stereo_ss")->name(), "ss");
	auto bad = [](const std::string& key, const std::string& value) {
		mrpt::config::CConfigFileMemory c;
		c.write("stereo_ss", key, value);
		SegmentationStereo::Parameters p;
		EXPECT_THROW(p.loadFromConfigFile(c, "stereo_ss"), lsm::ConfigError) << key << " = " << value;
	};
	bad("seg_kk", "1");
	bad("initial_method", "ss");
	bad("plane_model", "slanted");
	bad("segmenter", "slic");
	bad("seg_k", "0");
	bad("support_step_px", "0");
	bad("horizontal_max_m", "-5");
	bad("smoothness_weight", "abc");
	bad("initial_section", "stereo_ss");
	bad("min_valid_fraction", "1.5");
	bad("fit_facing_graze_deg", "95");
	bad("refine_band_px", "-1");
	bad("refine_step_px", "7");	 // more than refine_radius_px (6)
	bad("refine_colour_sigma", "0");
	mrpt::config::CConfigFileMemory facing;
	facing.write("stereo_ss", "fit_facing_graze_deg", 30);
	SegmentationStereo::Parameters pf;
	pf.loadFromConfigFile(facing, "stereo_ss");
	EXPECT_EQ(pf.fit_facing_graze_deg, 30);
	EXPECT_EQ(from_file.fit_facing_graze_deg, defaults.fit_facing_graze_deg);
	EXPECT_EQ(from_file.refine_band_px, defaults.refine_band_px);
	EXPECT_EQ(from_file.refine_radius_px, defaults.refine_radius_px);
}

}  // namespace lsm::stereo

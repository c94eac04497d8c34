// Algorithm 1 on rendered pairs (lsm-sim camera and renderer): a single frontal step down is an
// occluding edge with the parallax the geometry predicts, a painted line on flat ground is not;
// and the bad-input contract (issue 5, part 5).
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cmath>
#include <limits>

#include "ConfigErrorOf.h"
#include "MotionTestScenes.h"
#include "lsm/motion/GroundProjection.h"
#include "lsm/motion/MotionDropOffDetector.h"

namespace lsm::motion
{
namespace
{
using mrpt::poses::CPose3D;
using Params = MotionDropOffDetector::Parameters;

constexpr double kLipX = 3.0;  //!< step_down.yaml / painted_line.yaml: the edge at x = 3
constexpr double kStepDepth = 0.2;	//!< step_down.yaml: lower ground at z = -0.2
constexpr double kGap = 0.5 / 15 * 5;  //!< 5 frames at 15 Hz and 0.5 m/s: the paper's N = 5 gap [m]

/** I2 at x = 0, I1 at x = kGap (the robot drives forward along +x); frame_gap 1 (two renders). */
FrameResult runPair(const test::SceneCamera& cam, Params p = Params())
{
	p.frame_gap = 1;
	MotionDropOffDetector det(p);
	const CPose3D T2(0, 0, 0, 0, 0, 0), T1(kGap, 0, 0, 0, 0, 0);
	const FrameResult first = det.processFrame(cam.render(T2, 1), cam.rig(), T2);
	EXPECT_EQ(first.status, FrameStatus::NoPredecessor);
	EXPECT_TRUE(first.edges.empty());
	return det.processFrame(cam.render(T1, 2), cam.rig(), T1);
}

bool nearX(const EdgeObservation& e, double x, double tol)
{
	return std::abs(e.ground_map.point1.x - x) <= tol && std::abs(e.ground_map.point2.x - x) <= tol;
}

/** Expected ground residual "up" of a point of the lower plane z = -depth seen at pixel (u, v) of
 * camera 1: where the ground homography puts it in camera 2 minus where it really is, along -v. */
double lowerPlaneParallax(const stereo::StereoRig& rig, const CPose3D& T1, const CPose3D& T2, double u, double v, double depth)
{
	const GroundCamera c1(rig, T1), c2(rig, T2);
	// Ray of (u, v) in the map frame, cut with z = -depth.
	const CPose3D& P = c1.T_map_cam;
	const auto R = P.getRotationMatrix();
	const double rc[3] = {(u - rig.cx) / rig.fx, (v - rig.cy) / rig.fy, 1.0};
	double d[3];
	for (int i = 0; i < 3; ++i) d[i] = R(i, 0) * rc[0] + R(i, 1) * rc[1] + R(i, 2) * rc[2];
	const double t = (-depth - P.z()) / d[2];
	double lx, ly, lz;
	c2.T_map_cam.inverseComposePoint(P.x() + t * d[0], P.y() + t * d[1], -depth, lx, ly, lz);
	const double v_true = rig.fy * ly / lz + rig.cy;
	const auto v_ground = applyHomography(groundHomography(c1, c2), cv::Point2d(u, v));
	return v_true - v_ground->y;  // "up" = -v: ground prediction minus truth
}
}  // namespace

TEST(MotionDropOffDetector, StepDownEdgeIsOccludingWithThePredictedParallax)
{
	const test::SceneCamera cam(test::dataFile("step_down.yaml"));
	const FrameResult r = runPair(cam);
	ASSERT_EQ(r.status, FrameStatus::Ok);
	const EdgeObservation* lip = nullptr;
	for (const auto& e : r.edges)
		if (nearX(e, kLipX, 0.05) && std::abs(e.ground_map.point1.y - e.ground_map.point2.y) > 2.0) lip = &e;
	ASSERT_NE(lip, nullptr) << "the lip (x = 3, across the image) was not matched";
	EXPECT_TRUE(lip->measured);
	EXPECT_TRUE(lip->occluding) << "delta_ab " << lip->delta_ab_px;
	// The lower surface just above the lip (5..30 px up, mean ~17 px) lags the ground prediction by
	// this much; the ground below the lip by nothing.
	const double v_lip = 0.5 * (lip->image_a.y + lip->image_b.y);
	double expected = 0;
	for (int dv = 5; dv <= 30; ++dv) expected += lowerPlaneParallax(cam.rig(), CPose3D(kGap, 0, 0, 0, 0, 0), CPose3D(), 320, v_lip - dv, kStepDepth) / 26;
	EXPECT_GT(expected, 1.0);  // ~1.5 px for 0.2 m at 3 m with this camera
	EXPECT_NEAR(lip->delta_a_px, expected, 0.4);
	EXPECT_NEAR(lip->delta_b_px, 0.0, 0.25);
	EXPECT_NEAR(lip->delta_ab_px, expected, 0.5);
	// Nothing else is occluding: every occluding edge lies on the lip.
	for (const auto& e : r.edges)
	{
		if (e.occluding) { EXPECT_TRUE(nearX(e, kLipX, 0.1)) << "false occluding edge at x " << e.ground_map.point1.x; }
	}
	ASSERT_EQ(r.occludingGroundSegments().size(), r.occludingCount());
}

TEST(MotionDropOffDetector, PaintedLineOnFlatGroundIsNotOccluding)
{
	const test::SceneCamera cam(test::dataFile("painted_line.yaml"));
	const FrameResult r = runPair(cam);
	ASSERT_EQ(r.status, FrameStatus::Ok);
	int measured_line_edges = 0;
	for (const auto& e : r.edges)
	{
		if (e.measured && (nearX(e, 3.0, 0.05) || nearX(e, 3.1, 0.05)))
		{
			++measured_line_edges;
			EXPECT_LT(std::abs(e.delta_ab_px), 0.25) << "line edge at x " << e.ground_map.point1.x;
		}
		EXPECT_FALSE(e.occluding) << "edge at x " << e.ground_map.point1.x << " delta_ab " << e.delta_ab_px;
	}
	EXPECT_EQ(measured_line_edges, 2) << "both sides of the line must be matched and measured";
}

TEST(MotionDropOffDetector, PaperFormulaAndOrbVariantsSeparateStepAndLine)
{
	const test::SceneCamera step(test::dataFile("step_down.yaml")), line(test::dataFile("painted_line.yaml"));
	Params paper;
	paper.feature_type = "gftt";  // the paper's formula needs point features
	paper.ground_compensation = false;	// delta_a = |da1m - da2m|, delta_b = |db1m - db2m|
	const FrameResult rs = runPair(step, paper), rl = runPair(line, paper);
	bool lip_occluding = false;
	for (const auto& e : rs.edges) lip_occluding |= e.occluding && nearX(e, kLipX, 0.05) && std::abs(e.ground_map.point1.y - e.ground_map.point2.y) > 2.0;
	EXPECT_TRUE(lip_occluding);
	for (const auto& e : rl.edges)
	{
		if (nearX(e, 3.0, 0.05) || nearX(e, 3.1, 0.05)) { EXPECT_FALSE(e.occluding) << "line edge delta_ab " << e.delta_ab_px; }
	}
	// ORB features and descriptor matching: the pair is processed and the lip is matched (on these
	// band-limited textures ORB finds too few corners above it to measure; see the file doc).
	Params orb;
	orb.feature_type = "orb";
	const FrameResult ro = runPair(step, orb);
	EXPECT_EQ(ro.status, FrameStatus::Ok);
	bool lip_matched = false;
	for (const auto& e : ro.edges) lip_matched |= nearX(e, kLipX, 0.05);
	EXPECT_TRUE(lip_matched);
}

TEST(MotionDropOffDetector, CornerFeaturesAndDenseBandsBothMeasureATexturedStep)
{
	// The StepDown test runs the default (dense); the corner path must find the same parallax.
	const test::SceneCamera cam(test::dataFile("step_down.yaml"));
	Params p;
	p.feature_type = "gftt";
	const FrameResult r = runPair(cam, p);
	const EdgeObservation* lip = nullptr;
	for (const auto& e : r.edges)
		if (nearX(e, kLipX, 0.05) && std::abs(e.ground_map.point1.y - e.ground_map.point2.y) > 2.0) lip = &e;
	ASSERT_NE(lip, nullptr);
	ASSERT_TRUE(lip->measured);
	EXPECT_TRUE(lip->occluding) << "delta_ab " << lip->delta_ab_px;
	const double v_lip = 0.5 * (lip->image_a.y + lip->image_b.y);
	double expected = 0;
	for (int dv = 7; dv <= 30; ++dv) expected += lowerPlaneParallax(cam.rig(), CPose3D(kGap, 0, 0, 0, 0, 0), CPose3D(), 320, v_lip - dv, kStepDepth) / 24;
	EXPECT_NEAR(lip->delta_a_px, expected, 0.4);
	EXPECT_NEAR(lip->delta_b_px, 0.0, 0.25);
}

TEST(MotionDropOffDetector, DenseBandsMeasureALipOnSurfacesTooSmoothForCorners)
{
	// The fence scene's path and parking lot: the Shi-Tomasi path finds too few corners to measure
	// the lip at 3 m; the dense band alignment measures it and finds the lower surface's lag.
	const test::SceneCamera cam(test::dataFile("step_down_smooth.yaml"));
	auto lipOf = [](const FrameResult& r) -> const EdgeObservation* {
		const EdgeObservation* lip = nullptr;
		for (const auto& e : r.edges)
			if (nearX(e, kLipX, 0.05) && std::abs(e.ground_map.point1.y - e.ground_map.point2.y) > 2.0) lip = &e;
		return lip;
	};
	Params corners;
	corners.feature_type = "gftt";
	const FrameResult rc = runPair(cam, corners);
	const EdgeObservation* lc = lipOf(rc);
	ASSERT_NE(lc, nullptr) << "the lip edge itself is visible: it must be matched";
	EXPECT_FALSE(lc->occluding);
	EXPECT_LT(std::min(lc->matches_above, lc->matches_below), corners.min_feature_matches) << "corners were found after all: the scene no longer tests this";

	const FrameResult rd = runPair(cam);  // defaults: dense
	const EdgeObservation* ld = lipOf(rd);
	ASSERT_NE(ld, nullptr);
	ASSERT_TRUE(ld->measured);
	EXPECT_TRUE(ld->occluding) << "delta_ab " << ld->delta_ab_px << " delta_b " << ld->delta_b_px << " below offset " << ld->below_offset_px << " parallax " << ld->ground_parallax_px;
	const double v_lip = 0.5 * (ld->image_a.y + ld->image_b.y);
	double expected = 0;
	for (int dv = 7; dv <= 30; ++dv) expected += lowerPlaneParallax(cam.rig(), CPose3D(kGap, 0, 0, 0, 0, 0), CPose3D(), 320, v_lip - dv, kStepDepth) / 24;
	EXPECT_NEAR(ld->delta_a_px, expected, 0.4);
	EXPECT_NEAR(ld->delta_b_px, 0.0, 0.25);
	for (const auto& e : rd.edges)
	{
		if (e.occluding) { EXPECT_TRUE(nearX(e, kLipX, 0.1)) << "false occluding edge at x " << e.ground_map.point1.x; }
	}
}

TEST(MotionDropOffDetector, GroundParallaxIsTheTranslationsImageMotionAndGatesTheDecision)
{
	const test::SceneCamera cam(test::dataFile("step_down.yaml"));
	const FrameResult r = runPair(cam);
	const EdgeObservation* lip = nullptr;
	for (const auto& e : r.edges)
		if (nearX(e, kLipX, 0.05) && std::abs(e.ground_map.point1.y - e.ground_map.point2.y) > 2.0) lip = &e;
	ASSERT_NE(lip, nullptr);
	ASSERT_TRUE(lip->occluding);
	// Same orientation in both frames (pure translation): the parallax is the ground point's own
	// image motion, from projecting its map point with both cameras.
	const GroundCamera c1(cam.rig(), CPose3D(kGap, 0, 0, 0, 0, 0)), c2(cam.rig(), CPose3D());
	const cv::Point2d mid = 0.5 * (cv::Point2d(lip->image_a) + cv::Point2d(lip->image_b));
	const auto g = c1.pixelToGround(mid.x, mid.y);
	ASSERT_TRUE(g);
	const auto p1 = c1.groundToPixel(g->x, g->y), p2 = c2.groundToPixel(g->x, g->y);
	ASSERT_TRUE(p1 && p2);
	const double expected = std::hypot(p2->x - p1->x, p2->y - p1->y);
	EXPECT_GT(expected, 3.0);
	// The midpoint of the matched overlap, not of the whole segment: allow a little.
	EXPECT_NEAR(lip->ground_parallax_px, expected, 0.05 * expected);
	// Above the lip's parallax, the same measurement decides nothing.
	Params p;
	p.min_ground_parallax_px = lip->ground_parallax_px * 1.5;
	const FrameResult r2 = runPair(cam, p);
	for (const auto& e : r2.edges) EXPECT_FALSE(e.occluding);
	// A ratio above the measured delta_ab / parallax rejects the lip; the absolute threshold alone keeps it.
	Params q;
	q.delta_ab_parallax_ratio = 1.2 * lip->delta_ab_px / lip->ground_parallax_px;
	bool kept = false;
	for (const auto& e : runPair(cam, q).edges) kept |= e.occluding && nearX(e, kLipX, 0.05);
	EXPECT_FALSE(kept);
}

TEST(MotionDropOffDetector, LongGapDecidesEdgesWhoseShortGapParallaxIsTooSmall)
{
	// The step at 3 m, the robot 0.167 m forward per 5 frames. With min_ground_parallax_px above
	// the 5-frame pair's parallax at the lip nothing is decided; the 15-frame pair triples it.
	const test::SceneCamera cam(test::dataFile("step_down.yaml"));
	std::vector<cv::Mat> images;
	for (int i = 0; i <= 15; ++i) images.push_back(cam.render(CPose3D(i * kGap / 5, 0, 0, 0, 0, 0), 40 + i));
	auto run = [&](int long_gap, double min_parallax) {
		Params p;
		p.long_frame_gap = long_gap;
		p.min_ground_parallax_px = min_parallax;
		MotionDropOffDetector det(p);
		FrameResult r;
		for (int i = 0; i <= 15; ++i)
		{
			const CPose3D T(i * kGap / 5, 0, 0, 0, 0, 0);
			r = det.processFrame(images[i], cam.rig(), T);
		}
		return r;
	};
	const FrameResult base = run(0, 0.0);
	double lip_parallax = 0;
	for (const auto& e : base.edges)
		if (e.occluding && nearX(e, kLipX, 0.05)) lip_parallax = std::max(lip_parallax, e.ground_parallax_px);
	ASSERT_GT(lip_parallax, 1.0) << "the 5-frame pair must see the lip";
	const double gate = 1.5 * lip_parallax;
	const FrameResult short_only = run(0, gate);
	for (const auto& e : short_only.edges) EXPECT_FALSE(e.occluding && nearX(e, kLipX, 0.05));
	const FrameResult both = run(15, gate);
	int long_lips = 0, per_segment_decided = 0;
	std::vector<int> decided(both.candidate_edges, 0);
	for (const auto& e : both.edges)
	{
		if (e.occluding && nearX(e, kLipX, 0.05))
		{
			EXPECT_TRUE(e.long_gap);
			EXPECT_NEAR(e.ground_parallax_px / lip_parallax, 3.0, 0.6);
			++long_lips;
		}
		if (e.measured && e.ground_parallax_px >= gate) per_segment_decided = std::max(per_segment_decided, ++decided[e.segment]);
	}
	EXPECT_GE(long_lips, 1);
	EXPECT_EQ(per_segment_decided, 1) << "a segment is decided by one pair only";
	Params bad;
	bad.long_frame_gap = 5;	 // not > frame_gap
	EXPECT_THROW(bad.validate("motion"), std::exception);
}

TEST(MotionDropOffDetector, DefaultGapOfFiveFramesFindsTheStep)
{
	const test::SceneCamera cam(test::dataFile("step_down.yaml"));
	MotionDropOffDetector det;	// frame_gap = 5
	FrameResult r;
	for (int i = 0; i <= 5; ++i)
	{
		const CPose3D T(i * kGap / 5, 0, 0, 0, 0, 0);
		r = det.processFrame(cam.render(T, 10 + i), cam.rig(), T);
		if (i < 5) { EXPECT_EQ(r.status, FrameStatus::NoPredecessor) << "frame " << i; }
	}
	ASSERT_EQ(r.status, FrameStatus::Ok);
	EXPECT_EQ(r.frame, 5);
	EXPECT_EQ(r.frame2, 0);
	int lips = 0;
	for (const auto& e : r.edges) lips += e.occluding && nearX(e, kLipX, 0.05) ? 1 : 0;
	EXPECT_GE(lips, 1);
	EXPECT_GT(r.timings.total_ms, 0.0);
	EXPECT_GE(r.timings.total_ms, r.timings.edges_ms + r.timings.features_ms);
}

TEST(MotionDropOffDetector, StandingStillAndPureRotationGiveNoDropOffs)
{
	const test::SceneCamera cam(test::dataFile("step_down.yaml"));
	Params p;
	p.frame_gap = 1;
	{
		MotionDropOffDetector det(p);
		const cv::Mat img = cam.render(CPose3D(), 1);
		det.processFrame(img, cam.rig(), CPose3D());
		const FrameResult r = det.processFrame(cam.render(CPose3D(), 2), cam.rig(), CPose3D());
		EXPECT_EQ(r.status, FrameStatus::NoMotion);
		EXPECT_TRUE(r.edges.empty());
		EXPECT_EQ(r.occludingCount(), 0u);
	}
	{
		MotionDropOffDetector det(p);
		const CPose3D T2(0, 0, 0, 0, 0, 0), T1(0, 0, 0, 8 * M_PI / 180, 0, 0);
		det.processFrame(cam.render(T2, 1), cam.rig(), T2);
		const FrameResult r = det.processFrame(cam.render(T1, 2), cam.rig(), T1);
		EXPECT_EQ(r.status, FrameStatus::PureRotation);
		EXPECT_TRUE(r.edges.empty());
	}
}

TEST(MotionDropOffDetector, ImagesWithoutEdgesGiveNoDropOffs)
{
	const test::SceneCamera cam(test::dataFile("step_down.yaml"));
	Params p;
	p.frame_gap = 1;
	MotionDropOffDetector det(p);
	const cv::Mat blank(cam.rig().height, cam.rig().width, CV_8UC3, cv::Scalar(128, 128, 128));
	EXPECT_EQ(det.processFrame(blank, cam.rig(), CPose3D()).status, FrameStatus::NoPredecessor);
	const FrameResult r = det.processFrame(blank, cam.rig(), CPose3D(kGap, 0, 0, 0, 0, 0));
	EXPECT_EQ(r.status, FrameStatus::NoEdges);
	EXPECT_EQ(r.candidate_edges, 0);
	EXPECT_TRUE(r.edges.empty());
}

TEST(MotionDropOffDetector, ContractViolationsThrowNamingTheFrame)
{
	stereo::StereoRig rig;
	rig.width = 64, rig.height = 48, rig.fx = rig.fy = 50, rig.cx = 32, rig.cy = 24;
	MotionDropOffDetector det;
	const cv::Mat ok(48, 64, CV_8UC1, cv::Scalar(0));
	EXPECT_EQ(det.processFrame(ok, rig, CPose3D()).status, FrameStatus::NoPredecessor);
	try
	{
		det.processFrame(cv::Mat(40, 64, CV_8UC1, cv::Scalar(0)), rig, CPose3D());
		FAIL() << "expected an error for the image size";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_TRUE(lsm::test::contains(e.what(), "frame 1")) << e.what();
		EXPECT_TRUE(lsm::test::contains(e.what(), "64x40")) << e.what();
	}
	const double nan = std::numeric_limits<double>::quiet_NaN();
	EXPECT_THROW(det.processFrame(ok, rig, CPose3D(nan, 0, 0, 0, 0, 0)), std::invalid_argument);
	EXPECT_THROW(det.processFrame(cv::Mat(), rig, CPose3D()), std::invalid_argument);
	// The failed calls consumed no frame index and left the history usable.
	EXPECT_EQ(det.processFrame(ok, rig, CPose3D()).frame, 1);
}

TEST(MotionDropOffDetector, ParametersFromIniRejectUnknownKeysAndBadValues)
{
	mrpt::config::CConfigFileMemory cfg("[motion]\nframe_gap = 3\nmax_edge_slope_deg = 20\nfeature_type = orb\n");
	Params p;
	p.loadFromConfigFile(cfg, "motion");
	EXPECT_EQ(p.frame_gap, 3);
	EXPECT_DOUBLE_EQ(p.max_edge_slope_deg, 20.0);
	EXPECT_EQ(p.feature_type, "orb");
	const std::string unknown = lsm::test::configErrorOf([] {
		Params q;
		q.loadFromConfigFile(mrpt::config::CConfigFileMemory("[motion]\nframe_gapp = 3\n"), "motion");
	});
	EXPECT_TRUE(lsm::test::contains(unknown, "[motion] frame_gapp")) << unknown;
	const std::string bad = lsm::test::configErrorOf([] {
		Params q;
		q.loadFromConfigFile(mrpt::config::CConfigFileMemory("[motion]\nframe_gap = 0\n"), "motion");
	});
	EXPECT_TRUE(lsm::test::contains(bad, "[motion] frame_gap")) << bad;
	EXPECT_FALSE(lsm::test::configErrorOf([] {
					 Params q;
					 q.feature_type = "sift";
					 q.validate();
				 }).empty());
}
}  // namespace lsm::motion

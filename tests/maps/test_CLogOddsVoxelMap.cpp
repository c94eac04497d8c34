// CLogOddsVoxelMap: ray casting against a brute-force reference, the paper's update rules,
// scrolling, serialization, CMultiMetricMap .ini creation.
#include <gtest/gtest.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>

#include <map>
#include <random>
#include <set>
#include <tuple>

#include "lsm/maps/CLogOddsVoxelMap.h"

namespace
{
using lsm::CLogOddsVoxelMap;
using mrpt::math::TPoint3D;
using mrpt::math::TPoint3Df;
using Voxel = std::tuple<int, int, int>;

/** Brute force: the voxels a segment passes through, by sampling every 10 micrometres. */
std::set<Voxel> sampledVoxels(const lsm::VoxelGridGeometry& g, const TPoint3D& a, const TPoint3D& b)
{
	std::set<Voxel> out;
	const double len = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
	const int n = static_cast<int>(len / 1e-5) + 1;
	for (int i = 0; i <= n; ++i)
	{
		const double t = double(i) / n;
		const double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y), z = a.z + t * (b.z - a.z);
		const int ix = g.toIx(x), iy = g.toIy(y), iz = g.toIz(z);
		if (g.contains(ix, iy, iz)) out.emplace(ix, iy, iz);
	}
	return out;
}

std::set<Voxel> voxelsWith(const CLogOddsVoxelMap& m, int value)
{
	std::set<Voxel> out;
	const auto& g = m.geometry();
	for (int iz = 0; iz < g.nz; ++iz)
		for (int iy = 0; iy < g.ny; ++iy)
			for (int ix = 0; ix < g.nx; ++ix)
				if (m.logOdds(ix, iy, iz) == value) out.emplace(ix, iy, iz);
	return out;
}

TEST(CLogOddsVoxelMap, GeometryOfTheDefaultLocalGrid)
{
	const CLogOddsVoxelMap m;  // the paper's 10 m x 10 m x 4 m at 5 cm
	EXPECT_EQ(m.geometry().nx, 200);
	EXPECT_EQ(m.geometry().ny, 200);
	EXPECT_EQ(m.geometry().nz, 80);
	EXPECT_DOUBLE_EQ(m.geometry().x0, -5.0);
	EXPECT_DOUBLE_EQ(m.geometry().z0, -1.5);
	EXPECT_TRUE(m.isEmpty());
}

TEST(CLogOddsVoxelMap, RayCastingMatchesBruteForceReference)
{
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> u(-2.4, 2.4), uz(-0.4, 1.9);
	CLogOddsVoxelMap m(5.0, 5.0, 2.5, -0.5, 0.05);
	m.insertionOptions.free_margin_m = 0;  // the plain rule: misses all the way to the end voxel
	m.insertionOptions.free_margin_rel = 0;
	const auto& g = m.geometry();
	for (int trial = 0; trial < 25; ++trial)
	{
		m.clear();
		const TPoint3D s(u(rng), u(rng), uz(rng));
		const TPoint3Df p(static_cast<float>(u(rng)), static_cast<float>(u(rng)), static_cast<float>(uz(rng)));
		m.insertPointCloud({p}, s);
		const int ex = g.toIx(p.x), ey = g.toIy(p.y), ez = g.toIz(p.z);
		// Rays are cast to the centre of the end voxel; every voxel before it gets one miss.
		auto expected = sampledVoxels(g, s, TPoint3D(g.centreX(ex), g.centreY(ey), g.centreZ(ez)));
		expected.erase({ex, ey, ez});
		const auto misses = voxelsWith(m, -5);	// miss_prob 0.42 -> -5 in 1/16 log-odds units
		EXPECT_EQ(misses, expected) << "trial " << trial;
		EXPECT_EQ(m.logOdds(ex, ey, ez), 14) << "hit_prob 0.70 -> +14";
	}
}

TEST(CLogOddsVoxelMap, FreeSpaceStopsAMarginBeforeThePoint)
{
	CLogOddsVoxelMap m;	 // free_margin 0.10 m + 3 % of the range
	const auto& g = m.geometry();
	m.insertPointCloud({{2.025f, 0.025f, 1.025f}}, TPoint3D(0.025, 0.025, 1.025));
	// range 2.0 m -> margin 0.16 m: free space ends at x = 1.865; voxels entered before it are missed.
	EXPECT_EQ(m.logOdds(g.toIx(1.875), g.toIy(0.025), g.toIz(1.025)), -5);	// entered at x = 1.85
	EXPECT_EQ(m.logOdds(g.toIx(1.925), g.toIy(0.025), g.toIz(1.025)), 0);	// entered at x = 1.90
	EXPECT_EQ(m.logOdds(g.toIx(1.975), g.toIy(0.025), g.toIz(1.025)), 0);
	EXPECT_EQ(m.logOdds(g.toIx(2.025), g.toIy(0.025), g.toIz(1.025)), 14);
}

TEST(CLogOddsVoxelMap, OnePointPerVoxelPerTimeStep)
{
	CLogOddsVoxelMap m;
	const TPoint3D s(0, 0, 1.2);
	m.insertPointCloud({{2.01f, 0.01f, 0.01f}, {2.02f, 0.02f, 0.02f}, {2.03f, 0.03f, 0.03f}}, s);
	const auto& g = m.geometry();
	EXPECT_EQ(m.logOdds(g.toIx(2.01), g.toIy(0.01), g.toIz(0.01)), 14);	 // once, not three times
	// Mean point of the hits: (2.02, 0.02, 0.02) within the 1/256-voxel offset resolution.
	const auto p = m.voxelPoint(g.toIx(2.01), g.toIy(0.01), g.toIz(0.01));
	EXPECT_NEAR(p.x, 2.02, 0.001);
	EXPECT_NEAR(p.z, 0.02, 0.001);
	m.insertionOptions.decorrelate = false;
	m.clear();
	m.insertPointCloud({{2.01f, 0.01f, 0.01f}, {2.02f, 0.02f, 0.02f}}, s);
	EXPECT_EQ(m.logOdds(g.toIx(2.01), g.toIy(0.01), g.toIz(0.01)), 28);
}

TEST(CLogOddsVoxelMap, MeanPointIsTheRangeWeightedMeanOfEveryHit)
{
	// 40 steps of 25 points each in one voxel, at two ranges (weights (1/r)^4): the mean point is
	// the brute-force weighted mean within the 1/256-voxel offset resolution. Rounding the mean
	// after every point (as before) froze it once the weight had grown: later points moved it by
	// less than half a unit, so it stayed near the first steps' points.
	CLogOddsVoxelMap m;
	const auto& g = m.geometry();
	const TPoint3D near_s(0.0, 0.0, 0.0), far_s(-2.0, 0.0, 0.0);  // ranges ~2 m and ~4 m
	std::mt19937 rng(5);
	std::uniform_real_distribution<float> u(0.0f, 0.05f);
	double sw = 0, swx = 0, swy = 0, swz = 0;
	for (int step = 0; step < 40; ++step)
	{
		const TPoint3D s = step % 2 ? far_s : near_s;
		std::vector<TPoint3Df> pts;
		for (int i = 0; i < 25; ++i)
		{
			// the first steps' points lie in the voxel's lower half in x, the later ones in its upper half
			const float x = 2.0f + (step < 10 ? 0.5f * u(rng) : 0.025f + 0.5f * u(rng)), y = u(rng), z = u(rng);
			pts.push_back({x, y, z});
			const double r2 = (x - s.x) * (x - s.x) + (y - s.y) * (y - s.y) + (z - s.z) * (z - s.z), w = 1.0 / (r2 * r2);
			sw += w, swx += w * x, swy += w * y, swz += w * z;
		}
		m.insertPointCloud(pts, s);
	}
	const int ix = g.toIx(2.01), iy = g.toIy(0.01), iz = g.toIz(0.01);
	const auto p = m.voxelPoint(ix, iy, iz);
	const double unit = g.resolution_m / 256;
	EXPECT_NEAR(p.x, swx / sw, 1.5 * unit);
	EXPECT_NEAR(p.y, swy / sw, 1.5 * unit);
	EXPECT_NEAR(p.z, swz / sw, 1.5 * unit);
	EXPECT_NEAR(m.pointWeight(ix, iy, iz), sw, 1e-4 * sw);
}

TEST(CLogOddsVoxelMap, AVoxelHitInAStepIsNotDecrementedAndMissesCountOnce)
{
	CLogOddsVoxelMap m;
	const auto& g = m.geometry();
	const TPoint3D s(0.025, 0.025, 1.025);
	// B lies on the ray to A; two rays (to A and C) share their first voxels.
	const TPoint3Df A(2.025f, 0.025f, 1.025f), B(1.025f, 0.025f, 1.025f), C(2.025f, 0.075f, 1.025f);
	m.insertPointCloud({A, B, C}, s);
	EXPECT_EQ(m.logOdds(g.toIx(B.x), g.toIy(B.y), g.toIz(B.z)), 14);
	EXPECT_EQ(m.logOdds(g.toIx(0.525), g.toIy(0.025), g.toIz(1.025)), -5);	// on both rays: one miss
}

TEST(CLogOddsVoxelMap, VoteLetsTheRaysOutvoteAStrayPointInFrontOfASurface)
{
	// A (three points in one voxel) lies behind B (one point) on the same ray from s.
	const TPoint3D s(0.025, 0.025, 1.025);
	const TPoint3Df A1(2.02f, 0.02f, 1.02f), A2(2.025f, 0.025f, 1.025f), A3(2.03f, 0.03f, 1.03f), B(1.025f, 0.025f, 1.025f);
	for (double ratio : {0.0, 2.0, 3.0, 4.0})
	{
		CLogOddsVoxelMap m;
		m.insertionOptions.vote_ratio = ratio;
		const auto& g = m.geometry();
		m.insertPointCloud({A1, A2, A3, B}, s);
		// The ray to A carries A's 3 points through B's voxel (1 point): B loses when 3 > ratio * 1.
		const int expect_b = (ratio > 0 && 3 > ratio) ? -5 : 14;
		EXPECT_EQ(m.logOdds(g.toIx(B.x), g.toIy(B.y), g.toIz(B.z)), expect_b) << "ratio " << ratio;
		EXPECT_EQ(m.logOdds(g.toIx(A2.x), g.toIy(A2.y), g.toIz(A2.z)), 14) << "nothing passes through A";
		EXPECT_EQ(m.logOdds(g.toIx(0.525), g.toIy(0.025), g.toIz(1.025)), -5) << "free voxels: one miss";
	}
}

TEST(CLogOddsVoxelMap, ClampsAndBecomesOccupiedAfterRepeatedHits)
{
	CLogOddsVoxelMap m;
	const auto& g = m.geometry();
	const TPoint3Df p(1.5f, 1.5f, 0.02f);
	const int ix = g.toIx(p.x), iy = g.toIy(p.y), iz = g.toIz(p.z);
	m.insertPointCloud({p}, TPoint3D(0, 0, 1.2));
	EXPECT_FALSE(m.isOccupied(ix, iy, iz));	 // p = 0.70 < occupied_prob 0.80
	m.insertPointCloud({p}, TPoint3D(0, 0, 1.2));
	EXPECT_TRUE(m.isOccupied(ix, iy, iz));	// 28/16 -> p = 0.85
	for (int i = 0; i < 20; ++i) m.insertPointCloud({p}, TPoint3D(0, 0, 1.2));
	EXPECT_NEAR(m.probability(ix, iy, iz), 0.97, 0.01);	 // clamp_max_prob
	EXPECT_EQ(m.countOccupied(), 1u);
}

TEST(CLogOddsVoxelMap, RangeDependentHitScalesTheIncrementBeyondTheReferenceRange)
{
	// hit_prob 0.70 -> +14 LUT steps (1/16). With hit_range_ref_m = 2, a point at range r > 2 adds
	// lround(14 * (2 / r)^2): at 4 m 3.5 -> 4, at 7.5 m 0.996 -> 1; at 1.5 m the full 14.
	CLogOddsVoxelMap m;
	m.insertionOptions.hit_range_ref_m = 2.0;
	const auto& g = m.geometry();
	// Voxel centres straight ahead of a sensor at the same height (the increment uses the centre's range).
	const TPoint3D s(g.centreX(g.toIx(-4.0)), g.centreY(g.toIy(0.0)), g.centreZ(g.toIz(1.0)));
	auto at = [&](double dx) { return TPoint3Df(static_cast<float>(s.x + dx), static_cast<float>(s.y), static_cast<float>(s.z)); };
	m.insertPointCloud({at(1.5), at(4.0), at(7.5)}, s);
	auto lo = [&](const TPoint3Df& p) { return m.logOdds(g.toIx(p.x), g.toIy(p.y), g.toIz(p.z)); };
	EXPECT_EQ(lo(at(1.5)), 14);
	EXPECT_EQ(lo(at(4.0)), 4);
	EXPECT_EQ(lo(at(7.5)), 1);
	// Off (the default): every hit adds 14.
	CLogOddsVoxelMap plain;
	plain.insertPointCloud({at(7.5)}, s);
	EXPECT_EQ(plain.logOdds(g.toIx(at(7.5).x), g.toIy(at(7.5).y), g.toIz(at(7.5).z)), 14);
}

TEST(CLogOddsVoxelMap, OccupiedColumnBitsMarkExactlyTheOccupiedVoxels)
{
	// 100 levels: two words per column, the second one partly used. Random surfaces, each point
	// inserted three times so that most end voxels pass the occupancy threshold and some stay below.
	CLogOddsVoxelMap m(4.0, 3.0, 5.0, -1.5, 0.05);
	const auto& g = m.geometry();
	ASSERT_EQ(g.nz, 100);
	std::mt19937 rng(7);
	std::uniform_real_distribution<float> ux(-1.9f, 1.9f), uy(-1.4f, 1.4f), uz(-1.4f, 3.4f);
	std::vector<TPoint3Df> pts;
	for (int i = 0; i < 3000; ++i) pts.emplace_back(ux(rng), uy(rng), uz(rng));
	for (int k = 0; k < 3; ++k) m.insertPointCloud(std::vector<TPoint3Df>(pts.begin(), pts.begin() + (k + 1) * 1000), TPoint3D(0, 0, 1.2));
	std::vector<uint64_t> bits;
	int words = 0;
	m.occupiedColumnBits(bits, words);
	ASSERT_EQ(words, 2);
	const size_t columns = static_cast<size_t>(g.nx) * g.ny;
	ASSERT_EQ(bits.size(), columns * 2);
	size_t occupied = 0;
	for (int iy = 0; iy < g.ny; ++iy)
		for (int ix = 0; ix < g.nx; ++ix)
			for (int iz = 0; iz < g.nz; ++iz)
			{
				const bool bit = (bits[(iz / 64) * columns + g.linear(ix, iy, 0)] >> (iz % 64)) & 1u;
				ASSERT_EQ(bit, m.isOccupied(ix, iy, iz)) << ix << " " << iy << " " << iz;
				occupied += bit;
			}
	EXPECT_EQ(occupied, m.countOccupied());
	EXPECT_GT(occupied, 500u);
	for (size_t c = 0; c < columns; ++c) EXPECT_EQ(bits[columns + c] >> 36, 0u);	// levels 100-127 do not exist
}

TEST(CLogOddsVoxelMap, IgnoresPointsBeyondMaxRangeAndOutsideTheGrid)
{
	CLogOddsVoxelMap m;
	m.insertionOptions.max_range_m = 3.0;
	EXPECT_EQ(m.insertPointCloud({{3.5f, 0, 0}, {20.0f, 0, 0}, {1.0f, 0, 0}}, TPoint3D(0, 0, 0.5)), 1u);
}

TEST(CLogOddsVoxelMap, RecentreKeepsWorldContent)
{
	CLogOddsVoxelMap m;
	const TPoint3Df p(3.0f, 1.0f, 0.5f);
	m.insertPointCloud({p}, TPoint3D(0, 0, 1.2));
	EXPECT_FALSE(m.recentre(1.0, 0.0));	 // within a quarter window: stays
	ASSERT_TRUE(m.recentre(3.0, 0.0));
	const auto& g = m.geometry();
	EXPECT_NEAR(g.x0, -2.0, 1e-9);
	EXPECT_EQ(m.logOdds(g.toIx(p.x), g.toIy(p.y), g.toIz(p.z)), 14);
	EXPECT_EQ(voxelsWith(m, 14).size(), 1u);
}

TEST(CLogOddsVoxelMap, RecentreWithAMoveDistanceFollowsClosely)
{
	// min_move_m = 0.5 (lsm-build's [build] window_recentre_m): 0.45 m off centre stays (9 voxels
	// of 5 cm), 0.5 m moves (10 voxels), along either axis, and the centre lands on the point
	CLogOddsVoxelMap m;
	const TPoint3Df p(3.0f, 1.0f, 0.5f);
	m.insertPointCloud({p}, TPoint3D(0, 0, 1.2));
	EXPECT_FALSE(m.recentre(0.45, -0.45, 0.5));
	ASSERT_TRUE(m.recentre(0.5, 0.0, 0.5));
	EXPECT_NEAR(m.geometry().x0, -4.5, 1e-9);
	EXPECT_NEAR(m.geometry().y0, -5.0, 1e-9);
	ASSERT_TRUE(m.recentre(0.5, -0.5, 0.5));
	EXPECT_NEAR(m.geometry().y0, -5.5, 1e-9);
	EXPECT_FALSE(m.recentre(0.5, -0.5, 0.0));  // at the centre: nothing to move, whatever the distance
	const auto& g = m.geometry();
	EXPECT_EQ(m.logOdds(g.toIx(p.x), g.toIy(p.y), g.toIz(p.z)), 14);
	// a negative distance is the quarter window
	EXPECT_FALSE(m.recentre(2.9, -0.5, -1.0));
	EXPECT_TRUE(m.recentre(3.0, -0.5, -1.0));
}

TEST(CLogOddsVoxelMap, RecentreInEveryDirectionKeepsEachVoxelAtItsWorldPosition)
{
	// Brute-force reference: every voxel of the moved window holds what the old window held at the
	// same world cell (log-odds, point weight, mean point), or the empty state if it was outside.
	for (const auto& [tx, ty] : std::vector<std::pair<double, double>>{{3, 0}, {-3, 0}, {0, 3}, {0, -3}, {2.6, -3.1}, {-2.7, 2.9}, {3.3, 3.2}, {-3.4, -2.6}})
	{
		CLogOddsVoxelMap m(6.0, 5.0, 2.0, -1.0, 0.1);
		std::mt19937 rng(11);
		std::uniform_real_distribution<float> ux(-2.9f, 2.9f), uy(-2.4f, 2.4f), uz(-0.9f, 0.9f);
		std::vector<TPoint3Df> pts;
		for (int i = 0; i < 4000; ++i) pts.emplace_back(ux(rng), uy(rng), uz(rng));
		m.insertPointCloud(pts, TPoint3D(0, 0, 0.5));
		const auto g0 = m.geometry();
		std::map<Voxel, std::tuple<int, float, float>> before;	// world cell -> (log-odds, weight, mean z)
		for (int iz = 0; iz < g0.nz; ++iz)
			for (int iy = 0; iy < g0.ny; ++iy)
				for (int ix = 0; ix < g0.nx; ++ix)
					before[{ix + static_cast<int>(std::lround(g0.x0 / g0.resolution_m)), iy + static_cast<int>(std::lround(g0.y0 / g0.resolution_m)), iz}] = {
						m.logOdds(ix, iy, iz), m.pointWeight(ix, iy, iz), m.voxelPoint(ix, iy, iz).z};
		ASSERT_TRUE(m.recentre(tx, ty)) << tx << " " << ty;
		const auto& g = m.geometry();
		int kept = 0;
		for (int iz = 0; iz < g.nz; ++iz)
			for (int iy = 0; iy < g.ny; ++iy)
				for (int ix = 0; ix < g.nx; ++ix)
				{
					const auto it = before.find({ix + static_cast<int>(std::lround(g.x0 / g.resolution_m)), iy + static_cast<int>(std::lround(g.y0 / g.resolution_m)), iz});
					if (it == before.end())
					{
						ASSERT_EQ(m.logOdds(ix, iy, iz), 0);
						ASSERT_EQ(m.pointWeight(ix, iy, iz), 0.0f);
						continue;
					}
					const auto [lo, w, z] = it->second;
					ASSERT_EQ(m.logOdds(ix, iy, iz), lo) << tx << " " << ty << " voxel " << ix << " " << iy << " " << iz;
					ASSERT_EQ(m.pointWeight(ix, iy, iz), w);
					ASSERT_FLOAT_EQ(m.voxelPoint(ix, iy, iz).z, z);
					kept += lo != 0;
				}
		EXPECT_GT(kept, 300) << tx << " " << ty;
	}
}

TEST(CLogOddsVoxelMap, SerializationRoundTrip)
{
	CLogOddsVoxelMap m(4.0, 3.0, 2.0, -0.5, 0.1);
	m.insertionOptions.hit_prob = 0.8;
	m.insertionOptions.hit_range_ref_m = 3.5;
	m.insertPointCloud({{1.03f, 0.52f, 0.23f}, {-1.23f, 0.33f, 0.63f}}, TPoint3D(0, 0, 1.0));  // away from voxel faces
	mrpt::io::CMemoryStream buf;
	auto arch = mrpt::serialization::archiveFrom(buf);
	arch << m;
	buf.Seek(0);
	auto obj = arch.ReadObject();
	auto back = std::dynamic_pointer_cast<CLogOddsVoxelMap>(obj);
	ASSERT_TRUE(back);
	EXPECT_EQ(back->geometry().nx, m.geometry().nx);
	EXPECT_DOUBLE_EQ(back->insertionOptions.hit_prob, 0.8);
	EXPECT_DOUBLE_EQ(back->insertionOptions.hit_range_ref_m, 3.5);
	EXPECT_EQ(voxelsWith(*back, 22).size(), 2u);  // the two hits: hit_prob 0.8 -> +22
	for (int iz = 0; iz < m.geometry().nz; ++iz)
		for (int iy = 0; iy < m.geometry().ny; ++iy)
			for (int ix = 0; ix < m.geometry().nx; ++ix) ASSERT_EQ(back->logOdds(ix, iy, iz), m.logOdds(ix, iy, iz));
}

TEST(CLogOddsVoxelMap, InsertObservationTakesPointCloudsOnly)
{
	CLogOddsVoxelMap m;
	mrpt::obs::CObservationPointCloud pc;
	auto pts = mrpt::maps::CSimplePointsMap::Create();
	pts->insertPoint(2.0f, 0.0f, 0.0f);	 // sensor frame
	pc.pointcloud = pts;
	pc.sensorPose = mrpt::poses::CPose3D(0, 0, 1.0, 0, 0, 0);
	EXPECT_TRUE(m.insertObservation(pc, mrpt::poses::CPose3D(1.0, 0.5, 0, 0, 0, 0)));
	const auto& g = m.geometry();
	EXPECT_EQ(m.logOdds(g.toIx(3.0), g.toIy(0.5), g.toIz(1.0)), 14);
	EXPECT_FALSE(m.insertObservation(mrpt::obs::CObservationOdometry()));
	mrpt::opengl::CSetOfObjects vis;
	m.insertPointCloud({{3.0f, 0.5f, 1.0f}}, TPoint3D(1, 0.5, 1));
	m.getVisualizationInto(vis);
	EXPECT_EQ(vis.size(), 1u);
}
}  // namespace

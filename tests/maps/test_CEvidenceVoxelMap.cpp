// CEvidenceVoxelMap: once-per-frame counting, point kinds, threshold, clamp, decay, window
// recentring, serialization, CMultiMetricMap .ini creation, visualization, a large frame against
// a brute-force count.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <set>

#include "../common/TempDirTest.h"
#include "lsm/core/FileUtils.h"
#include "lsm/maps/CEvidenceVoxelMap.h"

namespace
{
using lsm::CEvidenceVoxelMap;
using lsm::EvidenceGrid;
using mrpt::math::TPoint3Df;
constexpr EvidenceGrid H = EvidenceGrid::Horizontal;
constexpr EvidenceGrid V = EvidenceGrid::Vertical;

/** Evidence of the cell containing p. */
float ev(const CEvidenceVoxelMap& m, EvidenceGrid g, const TPoint3Df& p)
{
	const auto& geo = m.geometry();
	return m.evidence(g, geo.toIx(p.x), geo.toIy(p.y), geo.toIz(p.z));
}

const TPoint3Df kA(1.02f, 0.52f, 0.03f), kB(2.52f, -1.03f, 0.77f);	// away from cell faces

TEST(CEvidenceVoxelMap, DefaultIsThePapersEmptyLocalGrid)
{
	const CEvidenceVoxelMap m;
	EXPECT_EQ(m.geometry().nx, 200);
	EXPECT_EQ(m.geometry().ny, 200);
	EXPECT_EQ(m.geometry().nz, 80);
	EXPECT_DOUBLE_EQ(m.geometry().resolution_m, 0.05);
	EXPECT_TRUE(m.isEmpty());
	EXPECT_EQ(m.frame(), 0u);
	EXPECT_EQ(ev(m, H, kA), 0.0f);
}

TEST(CEvidenceVoxelMap, ACellCountsOncePerFrameWhateverTheNumberOfPoints)
{
	CEvidenceVoxelMap m;
	std::vector<TPoint3Df> pts;
	std::mt19937 rng(3);
	std::uniform_real_distribution<float> u(0.005f, 0.045f);  // inside the 5 cm cell at (1.00, 0.50, 0.00)
	for (int i = 0; i < 1000; ++i) pts.emplace_back(1.0f + u(rng), 0.5f + u(rng), u(rng));
	pts.push_back(kB);
	const std::vector<uint8_t> kinds(pts.size(), lsm::kPointHorizontal);
	EXPECT_EQ(m.insertFrame(pts, kinds), 2u);  // two cells, one increment each
	EXPECT_EQ(ev(m, H, kA), 1.0f);
	EXPECT_EQ(ev(m, H, kB), 1.0f);
	EXPECT_EQ(ev(m, V, kA), 0.0f);
	EXPECT_EQ(m.insertFrame(pts, kinds), 2u);
	EXPECT_EQ(ev(m, H, kA), 2.0f);
	EXPECT_EQ(m.frame(), 2u);
}

TEST(CEvidenceVoxelMap, KindsChooseTheGridAndGeneralPointsFollowTheRule)
{
	CEvidenceVoxelMap m;
	EXPECT_EQ(m.insertFrame({kA, kB}, {lsm::kPointHorizontal, lsm::kPointVertical}), 2u);
	EXPECT_EQ(ev(m, H, kA), 1.0f);
	EXPECT_EQ(ev(m, V, kA), 0.0f);
	EXPECT_EQ(ev(m, V, kB), 1.0f);
	EXPECT_EQ(ev(m, H, kB), 0.0f);
	m.clear();
	EXPECT_EQ(m.insertFrame({kA, kB}, {0, 3}), 4u);	// general -> both grids (default)
	EXPECT_EQ(ev(m, H, kB), 1.0f);
	EXPECT_EQ(ev(m, V, kB), 1.0f);
	m.insertionOptions.general_points = CEvidenceVoxelMap::GeneralPoints::Vertical;
	EXPECT_EQ(m.insertFrame({kA}, {}), 1u);	 // no kinds = all general
	EXPECT_EQ(ev(m, V, kA), 2.0f);
	EXPECT_EQ(ev(m, H, kA), 1.0f);
	m.insertionOptions.general_points = CEvidenceVoxelMap::GeneralPoints::Ignore;
	EXPECT_EQ(m.insertFrame({kA}, {0}), 0u);
	EXPECT_THROW(m.insertFrame({kA, kB}, {1}), std::invalid_argument);
	// Outside the window or not finite: skipped.
	const float nan = std::numeric_limits<float>::quiet_NaN();
	EXPECT_EQ(m.insertFrame({{6.0f, 0, 0}, {0, 0, 2.6f}, {nan, 0, 0}}, {1, 1, 1}), 0u);
}

TEST(CEvidenceVoxelMap, OccupiedAboveTheThresholdAndClampedAtMax)
{
	CEvidenceVoxelMap m;
	m.insertionOptions.occupied_threshold = 2.0;
	m.insertionOptions.max_evidence = 5.0;
	const auto& g = m.geometry();
	for (int f = 1; f <= 3; ++f)
	{
		m.insertFrame({kA}, {lsm::kPointHorizontal});
		EXPECT_EQ(m.isOccupied(H, g.toIx(kA.x), g.toIy(kA.y), g.toIz(kA.z)), f == 3) << "frame " << f;	// 3 > 2, 2 is not
	}
	EXPECT_EQ(m.countOccupied(H), 1u);
	EXPECT_EQ(m.countOccupied(V), 0u);
	EXPECT_FALSE(m.isEmpty());
	for (int f = 0; f < 10; ++f) m.insertFrame({kA}, {lsm::kPointHorizontal});
	EXPECT_EQ(ev(m, H, kA), 5.0f);
	std::vector<std::tuple<int, int, int>> cells;
	m.forEachOccupied(H, [&](int ix, int iy, int iz) { cells.emplace_back(ix, iy, iz); });
	ASSERT_EQ(cells.size(), 1u);
	EXPECT_EQ(cells[0], std::make_tuple(g.toIx(kA.x), g.toIy(kA.y), g.toIz(kA.z)));
}

TEST(CEvidenceVoxelMap, DecayFadesOldEvidence)
{
	CEvidenceVoxelMap m;
	m.insertionOptions.decay_per_frame = 0.25;
	m.insertionOptions.occupied_threshold = 2.0;
	// Seen in frames 1-3: 1, 1 - 0.25 + 1 = 1.75, 1.75 - 0.25 + 1 = 2.5 (occupied).
	for (int f = 0; f < 3; ++f) m.insertFrame({kA}, {lsm::kPointVertical});
	EXPECT_FLOAT_EQ(ev(m, V, kA), 2.5f);
	EXPECT_EQ(m.countOccupied(V), 1u);
	// Two frames without it: 2.5 - 0.5 = 2.0, no longer occupied.
	m.insertFrame({kB}, {lsm::kPointVertical});
	m.insertFrame({}, {});
	EXPECT_FLOAT_EQ(ev(m, V, kA), 2.0f);
	EXPECT_EQ(m.countOccupied(V), 0u);
	EXPECT_FLOAT_EQ(ev(m, V, kB), 0.75f);
	// Long unseen: 0, never negative; seen again it restarts from 0.
	for (int f = 0; f < 20; ++f) m.insertFrame({}, {});
	EXPECT_EQ(ev(m, V, kA), 0.0f);
	m.insertFrame({kA}, {lsm::kPointVertical});
	EXPECT_FLOAT_EQ(ev(m, V, kA), 1.0f);
}

TEST(CEvidenceVoxelMap, RecentreKeepsWorldContent)
{
	CEvidenceVoxelMap m;
	const TPoint3Df p(3.02f, 1.02f, 0.52f), behind(-4.48f, 0.02f, 0.02f);
	m.insertFrame({p, behind}, {lsm::kPointHorizontal, lsm::kPointVertical});
	EXPECT_FALSE(m.recentre(1.0, 0.0));	 // within a quarter window: stays
	ASSERT_TRUE(m.recentre(3.0, 0.0));
	EXPECT_NEAR(m.geometry().x0, -2.0, 1e-9);
	EXPECT_EQ(ev(m, H, p), 1.0f);
	// `behind` left the window: nothing remains in the vertical grid.
	size_t nonzero = 0;
	const auto& g = m.geometry();
	for (int iz = 0; iz < g.nz; ++iz)
		for (int iy = 0; iy < g.ny; ++iy)
			for (int ix = 0; ix < g.nx; ++ix) nonzero += m.evidence(V, ix, iy, iz) > 0;
	EXPECT_EQ(nonzero, 0u);
	ASSERT_TRUE(m.recentre(-1.0, -3.0));  // back the other way, both axes
	EXPECT_NEAR(m.geometry().x0, -6.0, 1e-9);
	EXPECT_NEAR(m.geometry().y0, -8.0, 1e-9);
	EXPECT_EQ(ev(m, H, p), 1.0f);
	// with a move distance (lsm-build's window_recentre_m) it follows within 0.5 m
	EXPECT_FALSE(m.recentre(-0.55, -3.0, 0.5));
	ASSERT_TRUE(m.recentre(-0.5, -3.0, 0.5));
	EXPECT_NEAR(m.geometry().x0, -5.5, 1e-9);
	EXPECT_EQ(ev(m, H, p), 1.0f);
}

TEST(CEvidenceVoxelMap, SerializationRoundTripKeepsEvidenceAndDecayState)
{
	CEvidenceVoxelMap m(4.0, 3.0, 2.0, -0.5, 0.1);
	m.insertionOptions.decay_per_frame = 0.5;
	m.insertionOptions.general_points = CEvidenceVoxelMap::GeneralPoints::Horizontal;
	m.insertFrame({kA, kB}, {lsm::kPointVertical, lsm::kPointGeneral});
	m.insertFrame({kA}, {lsm::kPointVertical});
	m.insertFrame({}, {});
	mrpt::io::CMemoryStream buf;
	auto arch = mrpt::serialization::archiveFrom(buf);
	arch << m;
	buf.Seek(0);
	auto back = std::dynamic_pointer_cast<CEvidenceVoxelMap>(arch.ReadObject());
	ASSERT_TRUE(back);
	EXPECT_EQ(back->geometry().nx, 40);
	EXPECT_EQ(back->frame(), 3u);
	EXPECT_DOUBLE_EQ(back->insertionOptions.decay_per_frame, 0.5);
	EXPECT_EQ(back->insertionOptions.general_points, CEvidenceVoxelMap::GeneralPoints::Horizontal);
	EXPECT_FLOAT_EQ(ev(*back, V, kA), 1.0f);  // 1, +0.5, -0.5
	EXPECT_FLOAT_EQ(ev(*back, H, kB), 0.0f);  // 1 - 2 * 0.5
	m.insertFrame({kA}, {lsm::kPointVertical});
	back->insertFrame({kA}, {lsm::kPointVertical});
	const auto& g = m.geometry();
	for (const EvidenceGrid grid : {H, V})
		for (int iz = 0; iz < g.nz; ++iz)
			for (int iy = 0; iy < g.ny; ++iy)
				for (int ix = 0; ix < g.nx; ++ix) ASSERT_EQ(back->evidence(grid, ix, iy, iz), m.evidence(grid, ix, iy, iz));
}

const char* kIni = R"(
[MetricMaps]
evidenceVoxelMap_count = 1

[MetricMaps_evidenceVoxelMap_00_creationOpts]
size_x_m = 6
size_y_m = 4
size_z_m = 2
z_min_m = -0.5
resolution_m = 0.1

[MetricMaps_evidenceVoxelMap_00_insertOpts]
increment = 2
occupied_threshold = 3
decay_per_frame = 0.1
max_evidence = 9
general_points = ignore
)";

mrpt::maps::TSetOfMetricMapInitializers loadIni(const std::string& text)
{
	mrpt::config::CConfigFileMemory cfg(text);
	mrpt::maps::TSetOfMetricMapInitializers init;
	init.loadFromConfigFile(cfg, "MetricMaps");
	return init;
}

TEST(CEvidenceVoxelMap, CreatedFromAnIniBlockByCMultiMetricMap)
{
	mrpt::maps::CMultiMetricMap mm(loadIni(kIni));
	ASSERT_EQ(mm.maps.size(), 1u);
	const auto m = mm.mapByClass<CEvidenceVoxelMap>();
	ASSERT_TRUE(m);
	EXPECT_EQ(m->geometry().nx, 60);
	EXPECT_EQ(m->geometry().ny, 40);
	EXPECT_EQ(m->geometry().nz, 20);
	EXPECT_DOUBLE_EQ(m->geometry().z0, -0.5);
	EXPECT_DOUBLE_EQ(m->insertionOptions.increment, 2.0);
	EXPECT_DOUBLE_EQ(m->insertionOptions.occupied_threshold, 3.0);
	EXPECT_DOUBLE_EQ(m->insertionOptions.decay_per_frame, 0.1);
	EXPECT_DOUBLE_EQ(m->insertionOptions.max_evidence, 9.0);
	EXPECT_EQ(m->insertionOptions.general_points, CEvidenceVoxelMap::GeneralPoints::Ignore);
	m->insertFrame({kA}, {lsm::kPointHorizontal});
	EXPECT_FLOAT_EQ(ev(*m, H, kA), 2.0f);
}

TEST(CEvidenceVoxelMap, BadIniKeysAndValuesAreReported)
{
	const auto errorOf = [](const std::string& extra) {
		try
		{
			loadIni(std::string(kIni) + extra);
		}
		catch (const std::exception& e)
		{
			return std::string(e.what());
		}
		return std::string();
	};
	const std::string typo = errorOf("\n[MetricMaps_evidenceVoxelMap_00_insertOpts]\ndecay = 0.1\n");
	EXPECT_NE(typo.find("MetricMaps_evidenceVoxelMap_00_insertOpts"), std::string::npos) << typo;
	EXPECT_NE(typo.find("decay"), std::string::npos) << typo;
	EXPECT_NE(errorOf("\n[MetricMaps_evidenceVoxelMap_00_insertOpts]\ngeneral_points = sideways\n").find("general_points"), std::string::npos);
	EXPECT_NE(errorOf("\n[MetricMaps_evidenceVoxelMap_00_insertOpts]\nmax_evidence = 2\n").find("max_evidence"), std::string::npos);
	EXPECT_NE(errorOf("\n[MetricMaps_evidenceVoxelMap_00_creationOpts]\nresolution_m = 0\n").find("resolution_m"), std::string::npos);
}

TEST(CEvidenceVoxelMap, InsertObservationVisualizationAndTextExport)
{
	CEvidenceVoxelMap m;
	mrpt::obs::CObservationPointCloud pc;
	auto pts = mrpt::maps::CSimplePointsMap::Create();
	pts->insertPoint(2.02f, 0.02f, 0.02f);	// sensor frame
	pc.pointcloud = pts;
	pc.sensorPose = mrpt::poses::CPose3D(0, 0, 1.0, 0, 0, 0);
	m.insertionOptions.occupied_threshold = 0.5;
	EXPECT_TRUE(m.insertObservation(pc, mrpt::poses::CPose3D(1.0, 0.5, 0, 0, 0, 0)));
	EXPECT_FALSE(m.insertObservation(mrpt::obs::CObservationOdometry()));
	const TPoint3Df p(3.02f, 0.52f, 1.02f);
	EXPECT_EQ(ev(m, H, p), 1.0f);  // general -> both grids
	EXPECT_EQ(ev(m, V, p), 1.0f);
	// CPointsMap overload: vertical only.
	mrpt::maps::CSimplePointsMap more;
	more.insertPoint(kB.x, kB.y, kB.z);
	m.insertFrame(more, {lsm::kPointVertical});
	mrpt::opengl::CSetOfObjects vis;
	m.getVisualizationInto(vis);
	ASSERT_EQ(vis.size(), 2u);
	const auto h = std::dynamic_pointer_cast<mrpt::opengl::CPointCloudColoured>(vis.getByName("evidence_horizontal"));
	const auto v = std::dynamic_pointer_cast<mrpt::opengl::CPointCloudColoured>(vis.getByName("evidence_vertical"));
	ASSERT_TRUE(h && v);
	EXPECT_EQ(h->size(), 1u);
	EXPECT_EQ(v->size(), 2u);
}

TEST(CEvidenceVoxelMap, LargeFrameMatchesABruteForceCount)
{
	// A 640x480 frame's worth of points (307200) over a 4 m x 4 m x 1 m block, kinds mixed.
	CEvidenceVoxelMap m;
	std::mt19937 rng(11);
	std::uniform_real_distribution<float> ux(0.1f, 4.1f), uy(-2.0f, 2.0f), uz(-0.3f, 0.7f);
	std::vector<TPoint3Df> pts(640 * 480);
	std::vector<uint8_t> kinds(pts.size());
	for (size_t i = 0; i < pts.size(); ++i) pts[i] = {ux(rng), uy(rng), uz(rng)}, kinds[i] = static_cast<uint8_t>(rng() % 4);
	std::set<size_t> hCells, vCells;
	const auto& g = m.geometry();
	for (size_t i = 0; i < pts.size(); ++i)
	{
		const size_t c = g.linear(g.toIx(pts[i].x), g.toIy(pts[i].y), g.toIz(pts[i].z));
		if (kinds[i] != lsm::kPointVertical) hCells.insert(c);	// general -> both
		if (kinds[i] != lsm::kPointHorizontal) vCells.insert(c);
	}
	const auto t0 = std::chrono::steady_clock::now();
	const size_t touched = m.insertFrame(pts, kinds);
	const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
	std::printf("[ measured ] insertFrame of %zu points: %.2f ms, %zu cell increments\n", pts.size(), ms, touched);
	EXPECT_EQ(touched, hCells.size() + vCells.size());
	m.insertionOptions.occupied_threshold = 0.5;
	EXPECT_EQ(m.countOccupied(H), hCells.size());
	EXPECT_EQ(m.countOccupied(V), vCells.size());
}

class CEvidenceVoxelMapFiles : public lsm::test::TempDirTest
{
};

TEST_F(CEvidenceVoxelMapFiles, TextExportListsOccupiedCellsOfBothGrids)
{
	CEvidenceVoxelMap m;
	m.insertionOptions.occupied_threshold = 0.5;
	m.insertFrame({kA, kB}, {lsm::kPointHorizontal, lsm::kPointVertical});
	m.saveMetricMapRepresentationToFile(path("ev"));
	const std::string text = lsm::readTextFile(path("ev_evidence_cells.txt"));
	EXPECT_NE(text.find(" H 1\n"), std::string::npos) << text;
	EXPECT_NE(text.find(" V 1\n"), std::string::npos) << text;
	EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
}
}  // namespace

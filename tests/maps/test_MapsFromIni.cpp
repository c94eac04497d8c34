// Every lsm map can be created from a CMultiMetricMap .ini block (DESIGN §6: registration is lost
// silently when a library is dropped, so this asserts the maps are really there).
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/CMultiMetricMap.h>

#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CSafetyGridMap.h"

namespace
{
const char* kIni = R"(
[MetricMaps]
logOddsVoxelMap_count = 1
safetyGridMap_count = 1

[MetricMaps_logOddsVoxelMap_00_creationOpts]
size_x_m = 6
size_y_m = 4
size_z_m = 2
z_min_m = -0.5
resolution_m = 0.1

[MetricMaps_logOddsVoxelMap_00_insertOpts]
hit_prob = 0.75
occupied_prob = 0.9

[MetricMaps_safetyGridMap_00_creationOpts]
resolution_m = 0.05
min_x = -2
max_x = 2
min_y = -1
max_y = 1
)";

mrpt::maps::TSetOfMetricMapInitializers load(const std::string& text)
{
	mrpt::config::CConfigFileMemory cfg(text);
	mrpt::maps::TSetOfMetricMapInitializers init;
	init.loadFromConfigFile(cfg, "MetricMaps");
	return init;
}

TEST(MapsFromIni, MultiMetricMapHoldsTheLsmMaps)
{
	mrpt::maps::CMultiMetricMap mm(load(kIni));
	ASSERT_EQ(mm.maps.size(), 2u);
	const auto voxels = mm.mapByClass<lsm::CLogOddsVoxelMap>();
	const auto safety = mm.mapByClass<lsm::CSafetyGridMap>();
	ASSERT_TRUE(voxels);
	ASSERT_TRUE(safety);
	EXPECT_EQ(voxels->geometry().nx, 60);
	EXPECT_EQ(voxels->geometry().nz, 20);
	EXPECT_DOUBLE_EQ(voxels->insertionOptions.hit_prob, 0.75);
	EXPECT_EQ(safety->data().geom.width, 80);
}

TEST(MapsFromIni, UnknownKeyIsReportedWithSectionAndKey)
{
	std::string bad = kIni;
	bad += "\n[MetricMaps_logOddsVoxelMap_00_creationOpts]\nresolutoin_m = 0.1\n";
	try
	{
		load(bad);
		FAIL() << "expected an error";
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("MetricMaps_logOddsVoxelMap_00_creationOpts"), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("resolutoin_m"), std::string::npos) << e.what();
	}
}

TEST(MapsFromIni, BadValueIsReported)
{
	std::string bad = kIni;
	bad += "\n[MetricMaps_logOddsVoxelMap_00_insertOpts]\nmiss_prob = 0.7\n";
	EXPECT_THROW(load(bad), std::exception);
}
}  // namespace

#pragma once
/** @file LiveTestUtils.h  Helpers of tests/live: the replay configuration and map agreement. */
#include <mrpt/obs/CObservationStereoImages.h>

#include "BuildTestScene.h"
#include "lsm/live/LiveRunner.h"
#include "lsm/live/register.h"

namespace lsm::live::test
{
using namespace lsm::pipeline::test;

inline std::string replayIni() { return std::string(LSM_SOURCE_DIR) + "/config/live-replay.ini"; }

/** Overrides of config/live-replay.ini replaying `camera_rawlog` and `rawlog` (laser,
 * odometry) at `speed` x real time (the simulated camera runs at 15 Hz). */
inline std::vector<lsm::ConfigOverride> replayOverrides(const std::string& camera_rawlog, const std::string& rawlog, double speed)
{
	registerAllClasses_lsm_live();
	return {{"CAMERA", "rawlog_file", camera_rawlog},
			{"CAMERA", "process_rate", std::to_string(15 * speed)},
			{"LIDAR", "rawlog_file", rawlog},
			{"LIDAR", "speed", std::to_string(speed)},
			{"ODOMETRY", "rawlog_file", rawlog},
			{"ODOMETRY", "speed", std::to_string(speed)},
			{"live", "status_every_s", "0"},
			{"live", "pipeline_config", std::string(LSM_SOURCE_DIR) + "/config/build-cs.ini"}};
}

/** Share of the cells labelled (not UNKNOWN) in both maps that carry the same label, and the
 * number of such cells. Both maps must share the grid geometry. */
inline std::pair<double, int> agreement(const SafetyMapData& a, const SafetyMapData& b)
{
	int both = 0, same = 0;
	for (int iy = 0; iy < a.geom.height; ++iy)
		for (int ix = 0; ix < a.geom.width; ++ix)
		{
			const Label la = a.labelAt(ix, iy);
			const Label lb = b.labelAtPoint(a.geom.centreX(ix), a.geom.centreY(iy));
			if (la == Label::Unknown || lb == Label::Unknown) continue;
			++both;
			same += la == lb;
		}
	return {both ? static_cast<double>(same) / both : 0.0, both};
}

}  // namespace lsm::live::test

#include "lsm/pose/register.h"

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/slam/registerAllClasses.h>

namespace lsm
{
void registerAllClasses_lsm_pose()
{
	// MRPT's libraries register their classes themselves; touching them keeps them linked (the maps
	// named in [pose_icp_MappingApplication] are created by name through that registry).
	mrpt::slam::registerAllClasses_mrpt_slam();
	(void)CLASS_ID(mrpt::obs::CObservation2DRangeScan);
	(void)CLASS_ID(mrpt::obs::CObservationOdometry);
	(void)CLASS_ID(mrpt::obs::CActionRobotMovement2D);
	(void)CLASS_ID(mrpt::maps::CSimplePointsMap);
	(void)CLASS_ID(mrpt::maps::COccupancyGridMap2D);
}
}  // namespace lsm

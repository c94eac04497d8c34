#include "lsm/maps/register.h"

#include <mrpt/rtti/CObject.h>

#include "lsm/maps/CEvidenceVoxelMap.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CMotionDropOffGrid.h"
#include "lsm/maps/CSafetyGridMap.h"

namespace lsm
{
void registerAllClasses_lsm_maps()
{
	mrpt::rtti::registerClass(CLASS_ID(lsm::CLogOddsVoxelMap));
	mrpt::rtti::registerClass(CLASS_ID(lsm::CEvidenceVoxelMap));
	mrpt::rtti::registerClass(CLASS_ID(lsm::CSafetyGridMap));
	mrpt::rtti::registerClass(CLASS_ID(lsm::CMotionDropOffGrid));
}
}  // namespace lsm

#include "lsm/sim/register.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationStereoImages.h>
#include <mrpt/rtti/CObject.h>

namespace lsm
{
void registerAllClasses_lsm_sim()
{
	// The observation classes live in mrpt-obs, which registers them itself; touching their class
	// info here keeps mrpt-obs linked into every binary that links lsm_sim.
	(void)CLASS_ID(mrpt::obs::CObservationStereoImages);
	(void)CLASS_ID(mrpt::obs::CObservation2DRangeScan);
	(void)CLASS_ID(mrpt::obs::CObservationOdometry);
}
}  // namespace lsm

#include "lsm/live/register.h"

#include "lsm/live/CRawlogReplaySensor.h"

namespace lsm
{
void registerAllClasses_lsm_live() { live::CRawlogReplaySensor::doRegister(); }
}  // namespace lsm

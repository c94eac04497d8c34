#include "lsm/safety/register.h"

namespace lsm
{
void registerAllClasses_lsm_safety() {}
}  // namespace lsm

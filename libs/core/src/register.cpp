#include "lsm/core/register.h"

namespace lsm
{
void registerAllClasses_lsm_core() {}
}  // namespace lsm

#include "lsm/motion/register.h"

namespace lsm
{
void registerAllClasses_lsm_motion() {}
}  // namespace lsm

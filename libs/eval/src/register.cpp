#include "lsm/eval/register.h"

namespace lsm
{
void registerAllClasses_lsm_eval() {}
}  // namespace lsm

#include "lsm/pipeline/register.h"

namespace lsm
{
void registerAllClasses_lsm_pipeline() {}
}  // namespace lsm

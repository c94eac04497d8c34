#include "lsm/importer/register.h"

namespace lsm
{
void registerAllClasses_lsm_importer() {}
}  // namespace lsm

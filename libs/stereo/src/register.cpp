#include "lsm/stereo/register.h"

namespace lsm
{
void registerAllClasses_lsm_stereo() {}
}  // namespace lsm

#include "lsm/core/Allocator.h"

#include <cstdlib>  // (defines __GLIBC__ on glibc)

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace lsm
{
bool retainFreedMemory()
{
#if defined(__GLIBC__)
	constexpr int kMmapThreshold = 512 << 20, kTrimThreshold = 1 << 30;
	const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
	const bool trim_ok = mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
	return mmap_ok && trim_ok;
#else
	return false;
#endif
}
}  // namespace lsm

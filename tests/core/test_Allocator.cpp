// retainFreedMemory: a large block is served from the heap (not mmap) and stays in the process
// when freed, so the next frame's buffer reuses it (glibc's mallinfo2 counters).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "lsm/core/Allocator.h"

#if defined(__GLIBC__)
#include <malloc.h>

TEST(Allocator, LargeBlocksAreReusedInsteadOfUnmapped)
{
	ASSERT_TRUE(lsm::retainFreedMemory());
	constexpr size_t kBlock = 96u << 20;  // the size of SGBM hh4's buffers at 640 x 480
	const size_t mapped_before = mallinfo2().hblkhd;
	char* a = static_cast<char*>(std::malloc(kBlock));
	ASSERT_NE(a, nullptr);
	std::memset(a, 1, kBlock);
	// Without the setting glibc maps a block this size on its own (hblkhd grows by it).
	EXPECT_LT(mallinfo2().hblkhd, mapped_before + kBlock);
	std::free(a);
	// Kept as free heap memory, not trimmed away.
	EXPECT_GE(mallinfo2().fordblks, kBlock);
	char* b = static_cast<char*>(std::malloc(kBlock));
	ASSERT_NE(b, nullptr);
	EXPECT_LT(mallinfo2().fordblks, kBlock);  // served from the freed block
	std::free(b);
}
#endif

#pragma once
/** @file Allocator.h
 * Process-wide allocator settings for the apps that process a stream of frames (lsm-build,
 * lsm-live). Libraries never call this: it changes the whole process.
 */

namespace lsm
{
/** Keeps the memory of freed large blocks in the process instead of handing it back to the OS.
 *
 * OpenCV's matchers allocate and free their working buffers on every call (SGBM's hh4 mode, which
 * the camera mounting check uses: about 80 MB at 640 x 480 with 64 disparities). glibc serves
 * blocks above its mmap threshold with mmap and unmaps them when freed, and trims the heap's free
 * top, so every frame touched its buffers anew, one page fault per 4 KB page. With the threshold at
 * 512 MB and trimming from 1 GB of free top, a freed block is reused by the next frame. Measured on
 * the auditorium scene (lsm-build, cs, 343 frames): minor page faults 466 000 -> 351 000, the
 * mounting check 166 -> 41 ms per frame (1.3 s less at the start of a run), the same peak memory
 * (1.22 GB); CS's per-frame rate unchanged. On ramp with SS (--method ss), whose segmentation
 * allocates per frame too: 15.4-16.7 -> 19.5-19.7 frames/s median, ss_segmentation 80-83 -> 42 ms,
 * minor page faults 1.34-1.42 M -> 0.37-0.38 M (two runs each).
 *
 * glibc only (mallopt); elsewhere it does nothing. Returns true when the settings were taken. */
bool retainFreedMemory();
}  // namespace lsm

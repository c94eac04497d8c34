#pragma once
/** @file ParallelFor.h
 * parallelFor(n, fn): calls fn(i) for i in [0, n) on all hardware threads, handing out indices
 * one at a time (dynamic scheduling). Plain std::thread, so an oversubscribed machine does not
 * pay for OpenMP's spin-waiting (measured: lsm-sim 10-50x slower under load with libgomp).
 * fn must be safe to call concurrently for different i.
 */
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace lsm
{
template <typename Fn>
void parallelFor(int n, Fn&& fn)
{
	const int threads = std::max(1, std::min<int>(n, static_cast<int>(std::thread::hardware_concurrency())));
	if (threads <= 1)
	{
		for (int i = 0; i < n; ++i) fn(i);
		return;
	}
	std::atomic<int> next{0};
	auto work = [&] {
		for (int i = next++; i < n; i = next++) fn(i);
	};
	std::vector<std::thread> pool;
	for (int t = 1; t < threads; ++t) pool.emplace_back(work);
	work();
	for (auto& th : pool) th.join();
}
}  // namespace lsm

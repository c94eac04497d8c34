#include "lsm/sim/SceneIndex.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lsm::sim
{
SceneIndex::SceneIndex(const Scene& scene, double cell_m) : scene_(scene), cell_m_(cell_m)
{
	double x1 = -1e300, y1 = -1e300;
	x0_ = 1e300, y0_ = 1e300;
	for (const auto& s : scene.solids)
	{
		x0_ = std::min(x0_, s.aabbMin().x()), y0_ = std::min(y0_, s.aabbMin().y());
		x1 = std::max(x1, s.aabbMax().x()), y1 = std::max(y1, s.aabbMax().y());
	}
	if (scene.solids.empty()) x0_ = y0_ = 0, x1 = y1 = 1;
	nx_ = std::max(1, static_cast<int>(std::ceil((x1 - x0_) / cell_m_)));
	ny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0_) / cell_m_)));
	cells_.resize(static_cast<size_t>(nx_) * ny_);
	for (size_t i = 0; i < scene.solids.size(); ++i)
	{
		const auto& s = scene.solids[i];
		const int ix0 = std::clamp(static_cast<int>(std::floor((s.aabbMin().x() - x0_) / cell_m_)), 0, nx_ - 1);
		const int ix1 = std::clamp(static_cast<int>(std::floor((s.aabbMax().x() - x0_) / cell_m_)), 0, nx_ - 1);
		const int iy0 = std::clamp(static_cast<int>(std::floor((s.aabbMin().y() - y0_) / cell_m_)), 0, ny_ - 1);
		const int iy1 = std::clamp(static_cast<int>(std::floor((s.aabbMax().y() - y0_) / cell_m_)), 0, ny_ - 1);
		for (int iy = iy0; iy <= iy1; ++iy)
			for (int ix = ix0; ix <= ix1; ++ix) cells_[static_cast<size_t>(iy) * nx_ + ix].push_back(static_cast<int>(i));
	}
}

const std::vector<int>& SceneIndex::solidsAt(double x, double y) const
{
	const int ix = static_cast<int>(std::floor((x - x0_) / cell_m_)), iy = static_cast<int>(std::floor((y - y0_) / cell_m_));
	if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return empty_;
	return cells_[static_cast<size_t>(iy) * nx_ + ix];
}

void SceneIndex::fillHit(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, SurfaceHit& hit) const
{
	hit.point = o + dir * hit.t;
	hit.normal = scene_.solids[hit.solid].planes()[hit.plane].n;
}

bool SceneIndex::castBruteForce(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double t_max, SurfaceHit& hit) const
{
	RayHit rh;
	hit.solid = -1;
	double best = t_max;
	for (size_t i = 0; i < scene_.solids.size(); ++i)
		if (scene_.solids[i].intersect(o, dir, 0.0, best, rh)) best = rh.t, hit.t = rh.t, hit.plane = rh.plane, hit.solid = static_cast<int>(i);
	if (hit.solid < 0) return false;
	fillHit(o, dir, hit);
	return true;
}

bool SceneIndex::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double t_max, SurfaceHit& hit) const
{
	// Clip the ray to the grid's xy box.
	const double x1 = x0_ + nx_ * cell_m_, y1 = y0_ + ny_ * cell_m_;
	double t0 = 0, t1 = t_max;
	for (int a = 0; a < 2; ++a)
	{
		const double lo = a ? y0_ : x0_, hi = a ? y1 : x1, oa = o[a], da = dir[a];
		if (std::abs(da) < 1e-15)
		{
			if (oa < lo || oa > hi) return false;
			continue;
		}
		double ta = (lo - oa) / da, tb = (hi - oa) / da;
		if (ta > tb) std::swap(ta, tb);
		t0 = std::max(t0, ta), t1 = std::min(t1, tb);
	}
	if (t0 > t1) return false;
	const Eigen::Vector3d p0 = o + dir * t0;
	int ix = std::clamp(static_cast<int>(std::floor((p0.x() - x0_) / cell_m_)), 0, nx_ - 1);
	int iy = std::clamp(static_cast<int>(std::floor((p0.y() - y0_) / cell_m_)), 0, ny_ - 1);
	const int sx = dir.x() > 0 ? 1 : -1, sy = dir.y() > 0 ? 1 : -1;
	const double inf = std::numeric_limits<double>::infinity();
	const double dtx = std::abs(dir.x()) > 1e-15 ? cell_m_ / std::abs(dir.x()) : inf;
	const double dty = std::abs(dir.y()) > 1e-15 ? cell_m_ / std::abs(dir.y()) : inf;
	double tnx = std::abs(dir.x()) > 1e-15 ? (x0_ + (ix + (sx > 0)) * cell_m_ - o.x()) / dir.x() : inf;
	double tny = std::abs(dir.y()) > 1e-15 ? (y0_ + (iy + (sy > 0)) * cell_m_ - o.y()) / dir.y() : inf;
	// Mailboxing: a solid spanning several cells is tested once per ray (per-thread stamps).
	thread_local std::vector<uint32_t> tested;
	thread_local uint32_t ray_id = 0;
	if (tested.size() < scene_.solids.size()) tested.assign(scene_.solids.size(), 0), ray_id = 0;
	if (++ray_id == 0) std::fill(tested.begin(), tested.end(), 0), ray_id = 1;
	double best = t_max;
	hit.solid = -1;
	RayHit rh;
	while (true)
	{
		for (int id : cells_[static_cast<size_t>(iy) * nx_ + ix])
		{
			if (tested[id] == ray_id) continue;
			tested[id] = ray_id;
			if (scene_.solids[id].intersect(o, dir, 0.0, best, rh)) best = rh.t, hit.t = rh.t, hit.plane = rh.plane, hit.solid = id;
		}
		const double t_exit = std::min(tnx, tny);
		if (best <= t_exit || t_exit > t1) break;
		if (tnx < tny)
		{
			ix += sx, tnx += dtx;
			if (ix < 0 || ix >= nx_) break;
		}
		else
		{
			iy += sy, tny += dty;
			if (iy < 0 || iy >= ny_) break;
		}
	}
	if (hit.solid < 0) return false;
	fillHit(o, dir, hit);
	return true;
}
}  // namespace lsm::sim

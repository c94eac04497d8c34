// Plane conversions (world <-> theta <-> disparity) and the robust per-segment plane fit.
#include "lsm/stereo/PlaneModels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lsm::stereo
{
namespace
{
/** Solves the m x m system M x = v (m <= 3) by Gaussian elimination with partial pivoting; false
 * when a pivot is below `rel_tol` times the largest diagonal entry (rank-deficient). */
bool solveSmall(int m, double M[3][3], double v[3], double x[3], double rel_tol = 1e-10)
{
	double scale = 0;
	for (int i = 0; i < m; ++i) scale = std::max(scale, std::abs(M[i][i]));
	if (!(scale > 0) || !std::isfinite(scale)) return false;
	for (int col = 0; col < m; ++col)
	{
		int piv = col;
		for (int r = col + 1; r < m; ++r)
			if (std::abs(M[r][col]) > std::abs(M[piv][col])) piv = r;
		if (std::abs(M[piv][col]) <= rel_tol * scale) return false;
		if (piv != col)
		{
			for (int c = 0; c < m; ++c) std::swap(M[col][c], M[piv][c]);
			std::swap(v[col], v[piv]);
		}
		for (int r = col + 1; r < m; ++r)
		{
			const double f = M[r][col] / M[col][col];
			for (int c = col; c < m; ++c) M[r][c] -= f * M[col][c];
			v[r] -= f * v[col];
		}
	}
	for (int r = m - 1; r >= 0; --r)
	{
		double s = v[r];
		for (int c = r + 1; c < m; ++c) s -= M[r][c] * x[c];
		x[r] = s / M[r][r];
		if (!std::isfinite(x[r])) return false;
	}
	return true;
}

/** Small deterministic generator (xorshift32) for RANSAC sampling. */
struct XorShift
{
	uint32_t s;
	explicit XorShift(uint32_t seed) : s(seed * 2654435761u + 1u) {}
	uint32_t next()
	{
		s ^= s << 13;
		s ^= s >> 17;
		s ^= s << 5;
		return s;
	}
};

/** Fit state over the free components `idx[0..m)`. */
struct Fitter
{
	const std::vector<float>& g;
	const std::vector<float>& d;
	int idx[3];
	int m;

	double predict(const double th[3], size_t i) const
	{
		double p = 0;
		for (int k = 0; k < m; ++k) p += th[k] * g[3 * i + idx[k]];
		return p;
	}
	/** Weighted least squares over samples with weights `w` (empty: all 1); false if degenerate. */
	bool solve(const std::vector<double>& w, double th[3]) const
	{
		double M[3][3] = {}, v[3] = {};
		for (size_t i = 0; i < d.size(); ++i)
		{
			const double wi = w.empty() ? 1.0 : w[i];
			if (wi <= 0) continue;
			for (int a = 0; a < m; ++a)
			{
				const double ga = g[3 * i + idx[a]];
				v[a] += wi * ga * d[i];
				for (int b = 0; b < m; ++b) M[a][b] += wi * ga * g[3 * i + idx[b]];
			}
		}
		return solveSmall(m, M, v, th);
	}
	int countInliers(const double th[3], double tol) const
	{
		int n = 0;
		for (size_t i = 0; i < d.size(); ++i) n += std::abs(predict(th, i) - d[i]) <= tol;
		return n;
	}
	/** Exact fit through the samples `pick[0..m)`; false if they are degenerate. */
	bool solveMinimal(const size_t pick[3], double th[3]) const
	{
		double M[3][3], v[3];
		for (int a = 0; a < m; ++a)
		{
			for (int b = 0; b < m; ++b) M[a][b] = g[3 * pick[a] + idx[b]];
			v[a] = d[pick[a]];
		}
		return solveSmall(m, M, v, th, 1e-6);
	}
};
}  // namespace

bool DisparityPlane::isFinite() const { return std::isfinite(a) && std::isfinite(b) && std::isfinite(e); }

PlaneBasis::PlaneBasis(const StereoRig& rig) : world_(true)
{
	if (!(rig.fx > 0) || !(rig.fy > 0) || !(rig.baseline_m > 0))
		throw std::invalid_argument("PlaneBasis: rig needs fx, fy and baseline_m > 0 (got fx=" + std::to_string(rig.fx) +
									", baseline_m=" + std::to_string(rig.baseline_m) + ")");
	const auto R = rig.T_robot_cam.getRotationMatrix();
	const double Kinv[3][3] = {{1 / rig.fx, 0, -rig.cx / rig.fx}, {0, 1 / rig.fy, -rig.cy / rig.fy}, {0, 0, 1}};
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j)
		{
			A_[i][j] = 0;
			for (int k = 0; k < 3; ++k) A_[i][j] += R(i, k) * Kinv[k][j];
		}
	fB_ = rig.fx * rig.baseline_m;
	t_[0] = rig.T_robot_cam.x();
	t_[1] = rig.T_robot_cam.y();
	t_[2] = rig.T_robot_cam.z();
}

PlaneBasis::PlaneBasis(int width, int height)
{
	const double s = std::max(1.0, 0.5 * std::max(width, height));
	A_[0][0] = A_[1][1] = 1 / s;
	A_[0][2] = -0.5 * (width - 1) / s;
	A_[1][2] = -0.5 * (height - 1) / s;
}

std::array<double, 3> PlaneBasis::feature(double c, double r) const
{
	return {A_[0][0] * c + A_[0][1] * r + A_[0][2], A_[1][0] * c + A_[1][1] * r + A_[1][2], A_[2][0] * c + A_[2][1] * r + A_[2][2]};
}

DisparityPlane PlaneBasis::disparityPlane(const std::array<double, 3>& th) const
{
	DisparityPlane p;
	p.a = A_[0][0] * th[0] + A_[1][0] * th[1] + A_[2][0] * th[2];
	p.b = A_[0][1] * th[0] + A_[1][1] * th[1] + A_[2][1] * th[2];
	p.e = A_[0][2] * th[0] + A_[1][2] * th[1] + A_[2][2] * th[2];
	return p;
}

std::optional<WorldPlane> PlaneBasis::worldPlane(const std::array<double, 3>& th, PlaneKind kind) const
{
	const double s = std::sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
	if (!world_ || !(s > 1e-12) || !std::isfinite(s)) return std::nullopt;
	WorldPlane p;
	p.kind = kind;
	p.nx = -th[0] / s;
	p.ny = -th[1] / s;
	p.nz = -th[2] / s;
	p.w = fB_ / s - (p.nx * t_[0] + p.ny * t_[1] + p.nz * t_[2]);
	const bool flip = kind == PlaneKind::Horizontal ? p.nz < 0 : p.w > 0;
	if (flip)
	{
		p.nx = -p.nx;
		p.ny = -p.ny;
		p.nz = -p.nz;
		p.w = -p.w;
	}
	if (kind == PlaneKind::Horizontal) p.nx = p.ny = 0, p.nz = 1;
	if (kind == PlaneKind::Vertical) p.nz = 0;
	return p;
}

std::optional<std::array<double, 3>> PlaneBasis::theta(const WorldPlane& pl) const
{
	const double k = pl.nx * t_[0] + pl.ny * t_[1] + pl.nz * t_[2] + pl.w;
	if (!world_ || !(std::abs(k) > 1e-9) || !std::isfinite(k)) return std::nullopt;
	const double f = -fB_ / k;
	return std::array<double, 3>{f * pl.nx, f * pl.ny, f * pl.nz};
}

std::optional<DisparityPlane> PlaneBasis::toDisparity(const WorldPlane& plane) const
{
	const auto th = theta(plane);
	if (!th) return std::nullopt;
	return disparityPlane(*th);
}

std::optional<PlaneFit> fitPlaneRobust(const std::vector<float>& g, const std::vector<float>& d, const std::array<bool, 3>& free,
									   const PlaneFitSettings& s, uint32_t seed)
{
	Fitter f{g, d, {0, 0, 0}, 0};
	for (int k = 0; k < 3; ++k)
		if (free[k]) f.idx[f.m++] = k;
	const size_t n = d.size();
	if (f.m == 0 || g.size() != 3 * n || n < static_cast<size_t>(std::max(s.min_points, f.m))) return std::nullopt;
	const double tol = s.inlier_px;
	double best[3] = {0, 0, 0};
	int best_inliers = -1;
	if (f.solve({}, best)) best_inliers = f.countInliers(best, tol);
	XorShift rng(seed);
	for (int it = 0; it < s.ransac_iterations; ++it)
	{
		size_t pick[3];
		for (int k = 0; k < f.m; ++k) pick[k] = rng.next() % n;
		double th[3];
		if (!f.solveMinimal(pick, th)) continue;
		const int in = f.countInliers(th, tol);
		if (in > best_inliers) best_inliers = in, std::copy(th, th + 3, best);
	}
	if (best_inliers < 0) return std::nullopt;
	std::vector<double> w(n);
	for (int it = 0; it < s.irls_iterations; ++it)
	{
		for (size_t i = 0; i < n; ++i)
		{
			const double r = (f.predict(best, i) - d[i]) / (3 * tol);  // Tukey biweight: no pull from gross outliers
			w[i] = std::abs(r) < 1 ? (1 - r * r) * (1 - r * r) : 0.0;
		}
		double th[3];
		if (!f.solve(w, th)) break;
		std::copy(th, th + 3, best);
	}
	PlaneFit out;
	for (int k = 0; k < f.m; ++k) out.theta[f.idx[k]] = best[k];
	if (!std::isfinite(out.theta[0]) || !std::isfinite(out.theta[1]) || !std::isfinite(out.theta[2])) return std::nullopt;
	for (size_t i = 0; i < n; ++i)
	{
		const double r = f.predict(best, i) - d[i];
		out.inliers += std::abs(r) <= tol;
		out.cost += std::min(r * r, 4 * tol * tol);
	}
	if (out.inliers < std::max<double>(f.m, s.min_inlier_fraction * n)) return std::nullopt;
	return out;
}

}  // namespace lsm::stereo

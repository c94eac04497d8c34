#include "lsm/sim/ConvexSolid.h"

#include <cmath>
#include <limits>

namespace lsm::sim
{
void ConvexSolid::addPlane(const Eigen::Vector3d& n, double d, int material)
{
	const double len = n.norm();
	planes_.push_back({n / len, d / len, material});
}

void ConvexSolid::setTopMaterial(int material)
{
	for (auto& p : planes_)
		if (p.n.z() > 0.5) p.material = material;
}

ConvexSolid ConvexSolid::prism(const std::vector<Eigen::Vector2d>& poly, double z0, double z1, int material)
{
	ConvexSolid s;
	Eigen::Vector3d mn(1e300, 1e300, z0), mx(-1e300, -1e300, z1);
	for (size_t i = 0; i < poly.size(); ++i)
	{
		const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
		const Eigen::Vector2d e = b - a;
		const Eigen::Vector3d n(e.y(), -e.x(), 0.0);  // outward for a CCW polygon
		s.addPlane(n, n.x() * a.x() + n.y() * a.y(), material);
		mn.x() = std::min(mn.x(), a.x()), mn.y() = std::min(mn.y(), a.y());
		mx.x() = std::max(mx.x(), a.x()), mx.y() = std::max(mx.y(), a.y());
	}
	s.addPlane({0, 0, 1}, z1, material);
	s.addPlane({0, 0, -1}, -z0, material);
	s.setAabb(mn, mx);
	return s;
}

ConvexSolid ConvexSolid::box(const Eigen::Vector3d& c, const Eigen::Vector3d& size, double yaw, int material)
{
	const double cy = std::cos(yaw), sy = std::sin(yaw);
	const Eigen::Vector2d ex(cy * size.x() / 2, sy * size.x() / 2), ey(-sy * size.y() / 2, cy * size.y() / 2);
	const Eigen::Vector2d c2(c.x(), c.y());
	return prism({c2 - ex - ey, c2 + ex - ey, c2 + ex + ey, c2 - ex + ey}, c.z() - size.z() / 2, c.z() + size.z() / 2, material);
}

ConvexSolid ConvexSolid::wedge(const Eigen::Vector2d& from, double dir, double length, double width, double z_from,
							   double z_to, double z_base, int material)
{
	const Eigen::Vector2d u(std::cos(dir), std::sin(dir)), v(-u.y(), u.x());
	const Eigen::Vector2d a = from - v * (width / 2), b = a + u * length, c = b + v * width, d = a + v * width;
	ConvexSolid s = prism({a, b, c, d}, z_base, std::max(z_from, z_to), material);
	// Replace the flat top by the inclined plane: z <= z_from + (z_to - z_from) * (p-from)·u / length.
	const double k = (z_to - z_from) / length;
	s.planes_.erase(s.planes_.begin() + 4);	 // the z <= z1 plane added by prism()
	const Eigen::Vector3d n(-k * u.x(), -k * u.y(), 1.0);
	s.addPlane(n, z_from - k * (u.x() * from.x() + u.y() * from.y()), material);
	return s;
}

bool ConvexSolid::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& dir, double t_min, double t_max, RayHit& hit) const
{
	double t_in = -std::numeric_limits<double>::infinity(), t_out = std::numeric_limits<double>::infinity();
	int entry = -1;
	for (size_t i = 0; i < planes_.size(); ++i)
	{
		const auto& p = planes_[i];
		const double denom = p.n.dot(dir);
		const double num = p.d - p.n.dot(o);
		if (std::abs(denom) < 1e-15)
		{
			if (num < 0) return false;	// parallel and outside
			continue;
		}
		const double t = num / denom;
		if (denom < 0)
		{
			if (t > t_in) t_in = t, entry = static_cast<int>(i);
		}
		else if (t < t_out)
			t_out = t;
		if (t_in > t_out) return false;
	}
	if (entry < 0 || t_in <= t_min || t_in >= t_max) return false;
	hit.t = t_in;
	hit.plane = entry;
	return true;
}

bool ConvexSolid::verticalInterval(double x, double y, double& z_lo, double& z_hi) const
{
	z_lo = -std::numeric_limits<double>::infinity();
	z_hi = std::numeric_limits<double>::infinity();
	for (const auto& p : planes_)
	{
		const double num = p.d - p.n.x() * x - p.n.y() * y;
		if (std::abs(p.n.z()) < 1e-12)
		{
			if (num < 0) return false;
			continue;
		}
		const double z = num / p.n.z();
		if (p.n.z() > 0)
			z_hi = std::min(z_hi, z);
		else
			z_lo = std::max(z_lo, z);
	}
	return z_lo < z_hi;
}

int ConvexSolid::topPlaneAt(double x, double y) const
{
	int best = -1;
	double best_z = std::numeric_limits<double>::infinity();
	for (size_t i = 0; i < planes_.size(); ++i)
	{
		const auto& p = planes_[i];
		if (p.n.z() <= 1e-12) continue;
		const double z = (p.d - p.n.x() * x - p.n.y() * y) / p.n.z();
		if (z < best_z) best_z = z, best = static_cast<int>(i);
	}
	return best;
}
}  // namespace lsm::sim

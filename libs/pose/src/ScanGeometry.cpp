#include "lsm/pose/ScanGeometry.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "lsm/core/Params.h"

namespace lsm::pose
{
void ScanGeometry::Parameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section, {"normal_radius_m", "normal_min_points", "normal_max_rms_m", "min_normals", "min_constraint"});
	LSM_LOAD_PARAM(normal_radius_m);
	LSM_LOAD_PARAM(normal_min_points);
	LSM_LOAD_PARAM(normal_max_rms_m);
	LSM_LOAD_PARAM(min_normals);
	LSM_LOAD_PARAM(min_constraint);
	requireInRange(section, "normal_radius_m", normal_radius_m, 1e-3, 2.0);
	requireInRange(section, "normal_min_points", normal_min_points, 3, 100);
	requirePositive(section, "normal_max_rms_m", normal_max_rms_m);
	requireInRange(section, "min_normals", min_normals, 3, 100000);
	requireInRange(section, "min_constraint", min_constraint, 0, 1e6);
}

void ScanGeometry::Parameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(normal_radius_m, "neighbourhood half-length along the scan for a normal [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(normal_min_points, "points a neighbourhood needs");
	MRPT_SAVE_CONFIG_VAR_COMMENT(normal_max_rms_m, "line-fit RMS above which a point gets no normal [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_normals, "fewer normals: OPEN (the scan constrains nothing)");
	MRPT_SAVE_CONFIG_VAR_COMMENT(min_constraint, "eigenvalue of sum n n^T below which a direction is unconstrained [points]");
}

namespace
{
/** Unit normal of the line through the neighbours of point i (scan order), or false. */
bool localNormal(const std::vector<mrpt::math::TPoint2D>& pts, size_t i, const ScanGeometry::Parameters& p, Eigen::Vector2d& n)
{
	const double r2 = p.normal_radius_m * p.normal_radius_m;
	auto within = [&](size_t j) {
		const double dx = pts[j].x - pts[i].x, dy = pts[j].y - pts[i].y;
		return dx * dx + dy * dy <= r2;
	};
	size_t lo = i, hi = i;
	while (lo > 0 && within(lo - 1)) --lo;
	while (hi + 1 < pts.size() && within(hi + 1)) ++hi;
	const size_t count = hi - lo + 1;
	if (count < static_cast<size_t>(p.normal_min_points)) return false;
	Eigen::Vector2d mean = Eigen::Vector2d::Zero();
	for (size_t j = lo; j <= hi; ++j) mean += Eigen::Vector2d(pts[j].x, pts[j].y);
	mean /= static_cast<double>(count);
	Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
	for (size_t j = lo; j <= hi; ++j)
	{
		const Eigen::Vector2d d = Eigen::Vector2d(pts[j].x, pts[j].y) - mean;
		cov += d * d.transpose();
	}
	cov /= static_cast<double>(count);
	const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
	// A line: the spread across it is small, and the neighbourhood really extends along it.
	if (std::sqrt(std::max(0.0, es.eigenvalues()(0))) > p.normal_max_rms_m) return false;
	if (es.eigenvalues()(1) <= es.eigenvalues()(0) * 4.0) return false;
	n = es.eigenvectors().col(0);
	return true;
}
}  // namespace

ScanGeometry::Result ScanGeometry::analyze(const std::vector<mrpt::math::TPoint2D>& points_robot, const Parameters& p)
{
	Result res;
	res.n_points = static_cast<int>(points_robot.size());
	Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
	for (size_t i = 0; i < points_robot.size(); ++i)
	{
		Eigen::Vector2d n;
		if (!localNormal(points_robot, i, p, n)) continue;
		A += n * n.transpose();
		++res.n_normals;
		res.normal_points.push_back(points_robot[i]);
		res.normals.emplace_back(n.x(), n.y());
	}
	const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(A);
	res.eig_min = std::max(0.0, es.eigenvalues()(0));
	res.eig_max = std::max(0.0, es.eigenvalues()(1));
	res.weak_dir_rad = std::atan2(es.eigenvectors()(1, 0), es.eigenvectors()(0, 0));
	if (res.n_normals < p.min_normals) res.category = Category::OPEN;
	else if (res.eig_min < p.min_constraint) res.category = Category::CORRIDOR;
	else res.category = Category::CONSTRAINED;
	return res;
}

std::vector<mrpt::math::TPoint2D> ScanGeometry::scanPoints(const mrpt::obs::CObservation2DRangeScan& scan)
{
	std::vector<mrpt::math::TPoint2D> pts;
	const size_t n = scan.getScanSize();
	pts.reserve(n);
	const double yaw = scan.sensorPose.yaw();
	const double c = std::cos(yaw), s = std::sin(yaw);
	for (size_t i = 0; i < n; ++i)
	{
		if (!scan.getScanRangeValidity(i)) continue;
		const double r = scan.getScanRange(i);
		if (!(r > 0) || !std::isfinite(r) || r >= scan.maxRange) continue;
		const double a = scan.getScanAngle(i);
		const double xs = r * std::cos(a), ys = r * std::sin(a);
		pts.emplace_back(scan.sensorPose.x() + c * xs - s * ys, scan.sensorPose.y() + s * xs + c * ys);
	}
	return pts;
}

ScanGeometry::Result ScanGeometry::analyze(const mrpt::obs::CObservation2DRangeScan& scan, const Parameters& p)
{
	return analyze(scanPoints(scan), p);
}

const char* toString(ScanGeometry::Category c)
{
	switch (c)
	{
		case ScanGeometry::Category::CONSTRAINED: return "CONSTRAINED";
		case ScanGeometry::Category::CORRIDOR: return "CORRIDOR";
		case ScanGeometry::Category::OPEN: return "OPEN";
	}
	return "?";
}
}  // namespace lsm::pose

#include "lsm/pose/TrajectoryError.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lsm::pose
{
namespace
{
struct Match
{
	Eigen::Vector3d est, truth;
};

std::vector<Match> matchByTime(const TimedPoses& est, const TimedPoses& truth)
{
	std::vector<Match> m;
	for (const auto& tp : truth)
	{
		const auto e = interpolatePose(est, tp.t);
		if (!e) continue;
		m.push_back({Eigen::Vector3d(e->x(), e->y(), e->z()), Eigen::Vector3d(tp.pose.x(), tp.pose.y(), tp.pose.z())});
	}
	return m;
}

TimedPoses transformed(const TimedPoses& est, const mrpt::poses::CPose3D& T)
{
	TimedPoses out = est;
	for (auto& tp : out) tp.pose = T + tp.pose;
	return out;
}
}  // namespace

AteResult ate(const TimedPoses& est, const TimedPoses& truth, bool planar)
{
	AteResult r;
	double sum2 = 0, sum = 0;
	for (const auto& m : matchByTime(est, truth))
	{
		Eigen::Vector3d d = m.est - m.truth;
		if (planar) d.z() = 0;
		const double e = d.norm();
		sum2 += e * e;
		sum += e;
		r.max_m = std::max(r.max_m, e);
		++r.n;
	}
	if (r.n == 0) return r;
	r.rmse_m = std::sqrt(sum2 / static_cast<double>(r.n));
	r.mean_m = sum / static_cast<double>(r.n);
	return r;
}

TimedPoses alignToFirstPose(const TimedPoses& est, const TimedPoses& truth)
{
	for (const auto& tp : truth)
	{
		const auto e = interpolatePose(est, tp.t);
		if (!e) continue;
		// T such that T + e = truth pose.
		return transformed(est, tp.pose + (-*e));
	}
	return est;
}

TimedPoses alignRigid(const TimedPoses& est, const TimedPoses& truth, bool planar)
{
	const auto m = matchByTime(est, truth);
	const int dims = planar ? 2 : 3;
	if (m.size() < static_cast<size_t>(dims)) return est;
	Eigen::MatrixXd src(dims, m.size()), dst(dims, m.size());
	for (size_t i = 0; i < m.size(); ++i)
	{
		src.col(i) = m[i].est.head(dims);
		dst.col(i) = m[i].truth.head(dims);
	}
	const Eigen::MatrixXd T = Eigen::umeyama(src, dst, false);
	if (planar)
		return transformed(est, mrpt::poses::CPose3D(T(0, 2), T(1, 2), 0.0, std::atan2(T(1, 0), T(0, 0)), 0.0, 0.0));
	mrpt::math::CMatrixDouble44 H;
	for (int r = 0; r < 4; ++r)
		for (int c = 0; c < 4; ++c) H(r, c) = T(r, c);
	return transformed(est, mrpt::poses::CPose3D(H));
}
}  // namespace lsm::pose

#include "lsm/core/Trajectory.h"

#include <mrpt/math/CQuaternion.h>
#include <mrpt/math/slerp.h>
#include <mrpt/poses/CPose3DQuat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace lsm
{
void writeTum(const std::string& path, const TimedPoses& poses)
{
	std::ostringstream s;
	s << "# timestamp x y z qx qy qz qw  (T_map_robot)\n" << std::fixed;
	for (const auto& tp : poses)
	{
		const mrpt::poses::CPose3DQuat q(tp.pose);
		s << std::setprecision(9) << tp.t << ' ' << std::setprecision(6) << q.x() << ' ' << q.y() << ' ' << q.z() << ' '
		  << std::setprecision(9) << q.quat().x() << ' ' << q.quat().y() << ' ' << q.quat().z() << ' ' << q.quat().r() << '\n';
	}
	writeTextFileAtomically(path, s.str());
}

TimedPoses readTum(const std::string& path)
{
	std::ifstream f(path);
	if (!f) throw std::runtime_error("cannot open trajectory file '" + path + "'");
	TimedPoses out;
	std::string line;
	int lineNo = 0;
	while (std::getline(f, line))
	{
		++lineNo;
		const auto first = line.find_first_not_of(" \t\r");
		if (first == std::string::npos || line[first] == '#') continue;
		std::istringstream ls(line);
		double v[8];
		for (double& x : v)
			if (!(ls >> x))
				throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": expected 8 numbers 't x y z qx qy qz qw'");
		for (double x : v)
			if (!std::isfinite(x)) throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": non-finite value");
		const double n = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
		if (n < 1e-6) throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": zero quaternion");
		mrpt::math::CQuaternionDouble q(v[7] / n, v[4] / n, v[5] / n, v[6] / n);
		TimedPose tp;
		tp.t = v[0];
		tp.pose = mrpt::poses::CPose3D(mrpt::poses::CPose3DQuat(v[1], v[2], v[3], q));
		if (!out.empty() && !(tp.t > out.back().t))
			throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": timestamps must increase");
		out.push_back(tp);
	}
	return out;
}

std::optional<mrpt::poses::CPose3D> interpolatePose(const TimedPoses& poses, double t)
{
	if (poses.empty() || t < poses.front().t - 1e-9 || t > poses.back().t + 1e-9) return std::nullopt;
	size_t lo = 0, hi = poses.size() - 1;
	while (hi - lo > 1)
	{
		const size_t mid = (lo + hi) / 2;
		(poses[mid].t <= t ? lo : hi) = mid;
	}
	const auto& a = poses[lo];
	const auto& b = poses[hi];
	if (hi == lo || b.t - a.t < 1e-12) return a.pose;
	const double w = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
	// SLERP in quaternion form, translation linear.
	const mrpt::poses::CPose3DQuat qa(a.pose), qb(b.pose);
	mrpt::math::CQuaternionDouble q;
	mrpt::math::slerp(qa.quat(), qb.quat(), w, q);
	return mrpt::poses::CPose3D(mrpt::poses::CPose3DQuat(
		qa.x() + w * (qb.x() - qa.x()), qa.y() + w * (qb.y() - qa.y()), qa.z() + w * (qb.z() - qa.z()), q));
}

mrpt::poses::CPose3D cameraPoseOnRobot(double x, double y, double z, double yaw_rad, double pitch_down_rad, double roll_rad)
{
	using mrpt::poses::CPose3D;
	// Body frame looking along robot yaw, pitched down (MRPT pitch > 0 turns +x towards -z).
	const CPose3D body = CPose3D(x, y, z, yaw_rad, pitch_down_rad, 0.0);
	// Body axes (x fwd, y left, z up) -> camera axes (z fwd, x right, y down), then roll about z_cam.
	const CPose3D bodyToCam = CPose3D(0, 0, 0, -M_PI / 2, 0, -M_PI / 2);
	return body + bodyToCam + CPose3D(0, 0, 0, roll_rad, 0, 0);
}

bool isFinitePose(const mrpt::poses::CPose3D& p)
{
	for (int i = 0; i < 6; ++i)
		if (!std::isfinite(p[i])) return false;
	return true;
}
}  // namespace lsm

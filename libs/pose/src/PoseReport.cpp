#include "lsm/pose/PoseReport.h"

#include <algorithm>
#include <cmath>

namespace lsm::pose
{
namespace
{
double percentile(std::vector<double> v, double q)
{
	if (v.empty()) return 0;
	std::sort(v.begin(), v.end());
	const size_t i = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * static_cast<double>(v.size()))) - (q > 0 ? 1 : 0));
	return v[i];
}
}  // namespace

nlohmann::json toJson(const AteResult& a) { return {{"rmse_m", a.rmse_m}, {"mean_m", a.mean_m}, {"max_m", a.max_m}, {"n", a.n}}; }

nlohmann::json poseReport(const PoseEstimator& est, const TimedPoses* truth)
{
	const auto& s = est.statistics();
	std::vector<double> ms;
	for (const auto& r : s.scan_log) ms.push_back(r.ms);
	nlohmann::json j = {{"mode", toString(est.mode())},
						{"effective_mode", toString(est.effectiveMode())},
						{"poses", est.trajectory().size()},
						{"odometry_readings", s.odometry_readings},
						{"scans", s.scans},
						{"scans_matched", s.scans_matched},
						{"scans_rejected", s.scans_rejected},
						{"scans_corridor", s.scans_corridor},
						{"scans_open", s.scans_open},
						{"map_insertions", s.map_insertions},
						{"out_of_order", s.out_of_order},
						{"scan_ms", {{"median", percentile(ms, 0.5)}, {"p95", percentile(ms, 0.95)}, {"max", percentile(ms, 1.0)}}},
						{"warnings", est.warnings()}};
	if (truth)
	{
		const TimedPoses& e = est.trajectory();
		j["ate"] = {{"first_pose_aligned", toJson(ate(alignToFirstPose(e, *truth), *truth))},
					{"rigid_aligned", toJson(ate(alignRigid(e, *truth), *truth))}};
	}
	return j;
}
}  // namespace lsm::pose

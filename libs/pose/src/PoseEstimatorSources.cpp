// PoseEstimator: source fallbacks (issue 3 §9) and queries.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "PoseEstimatorImpl.h"
#include "lsm/core/Params.h"

namespace lsm::pose
{
namespace
{
std::string formatNumber(double v)
{
	std::ostringstream o;
	o << v;	 // 2 s, not 2.000000 s
	return o.str();
}

std::string labelText(const std::string& label) { return label.empty() ? "any label" : "label '" + label + "'"; }

std::string noLaserText(const PoseEstimator::Parameters& p)
{
	return "[pose] mode = " + p.mode + " but there are no 2D laser scans (" + labelText(p.laser_label) + "): poses come from odometry";
}

std::string noSourceText(const PoseEstimator::Parameters& p)
{
	return "[pose] mode = " + p.mode + ": no " + (p.mode == "odometry" ? std::string() : "2D laser scans (" + labelText(p.laser_label) + ") and no ") +
		   "odometry (" + labelText(p.odometry_label) + ")";
}
}  // namespace

void PoseEstimator::Impl::warn(const std::string& msg)
{
	warnings.push_back(msg);
	owner.logStr(mrpt::system::LVL_WARN, msg);
}

void PoseEstimator::Impl::useFile(const std::string& why)
{
	if (p.trajectory_file.empty()) throwConfigError("pose", "trajectory_file", "no trajectory file given");
	traj = readTum(p.trajectory_file);
	if (traj.empty()) throw std::runtime_error("trajectory file '" + p.trajectory_file + "' holds no poses");
	if (!why.empty()) warn(why + ": using the poses of trajectory_file '" + p.trajectory_file + "'");
	effective = PoseMode::FILE;
	ours.reset();
	stock.reset();
}

void PoseEstimator::Impl::checkSources(double t, bool end_of_observations)
{
	if (mode == PoseMode::FILE || effective == PoseMode::FILE) return;
	// A run shorter than source_wait_s decides at its end: it has seen every source it will.
	const bool waited = end_of_observations || (t_first && t - *t_first >= p.source_wait_s);
	const bool needsOdometry = mode == PoseMode::ODOMETRY;
	const bool haveSource = seen_odometry || (!needsOdometry && seen_laser);
	if (!haveSource && waited)
	{
		const std::string msg = noSourceText(p) + (end_of_observations ? std::string(" in any observation") : " in the first " + formatNumber(p.source_wait_s) + " s of observations");
		if (p.trajectory_file.empty()) throw std::runtime_error(msg + "; give [pose] trajectory_file (or mode = file)");
		useFile(msg);
		return;
	}
	if (needsOdometry) return;
	if (!seen_laser && seen_odometry && waited && !warned_no_laser)
	{
		warned_no_laser = true;
		warn(noLaserText(p));
		effective = PoseMode::ODOMETRY;
	}
	if (seen_laser && effective == PoseMode::ODOMETRY) effective = mode;  // scans appeared: ICP resumes
}

void PoseEstimator::endOfObservations() { impl_->checkSources(impl_->t_last.value_or(impl_->t_first.value_or(0.0)), true); }

PoseMode PoseEstimator::resolveSources(const Parameters& p, bool has_laser, bool has_odometry, std::string* warning)
{
	const PoseMode m = p.poseMode();
	if (m == PoseMode::FILE) return m;
	const bool usesLaser = m != PoseMode::ODOMETRY;
	if (usesLaser && has_laser) return m;
	if (has_odometry)
	{
		if (usesLaser && warning) *warning = noLaserText(p);
		return PoseMode::ODOMETRY;
	}
	if (p.trajectory_file.empty()) throw std::runtime_error(noSourceText(p) + "; give [pose] trajectory_file (or mode = file)");
	if (warning) *warning = noSourceText(p) + ": using the poses of trajectory_file '" + p.trajectory_file + "'";
	return PoseMode::FILE;
}

std::optional<mrpt::poses::CPose3D> PoseEstimator::poseAt(double t) const
{
	const TimedPoses& tr = impl_->traj;
	const double tol = impl_->p.max_extrapolation_s;
	if (tr.empty()) return std::nullopt;
	if (t < tr.front().t) return tr.front().t - t <= tol ? std::optional(tr.front().pose) : std::nullopt;
	if (t <= tr.back().t) return interpolatePose(tr, t);
	const double dt = t - tr.back().t;
	if (dt > tol) return std::nullopt;
	const auto& b = tr.back().pose;
	if (tr.size() < 2 || tr.back().t - tr[tr.size() - 2].t < 1e-9) return b;
	// Constant velocity from the last two poses.
	const auto& a = tr[tr.size() - 2].pose;
	const double k = dt / (tr.back().t - tr[tr.size() - 2].t);
	const double dyaw = std::remainder(b.yaw() - a.yaw(), 2 * M_PI);
	return mrpt::poses::CPose3D(b.x() + k * (b.x() - a.x()), b.y() + k * (b.y() - a.y()), b.z() + k * (b.z() - a.z()), b.yaw() + k * dyaw, b.pitch(),
								b.roll());
}

const TimedPoses& PoseEstimator::trajectory() const { return impl_->traj; }
PoseMode PoseEstimator::mode() const { return impl_->mode; }
PoseMode PoseEstimator::effectiveMode() const { return impl_->effective; }
const PoseEstimator::Statistics& PoseEstimator::statistics() const { return impl_->stats; }
const std::vector<std::string>& PoseEstimator::warnings() const { return impl_->warnings; }
const PoseEstimator::Parameters& PoseEstimator::parameters() const { return impl_->p; }
}  // namespace lsm::pose

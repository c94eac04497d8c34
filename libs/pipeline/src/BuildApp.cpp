#include "lsm/pipeline/BuildApp.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "BuildReport.h"
#include "lsm/core/FileUtils.h"
#include "lsm/core/Params.h"
#include "lsm/core/RawlogWriter.h"
#include "lsm/core/SafetyMapFiles.h"
#include "lsm/pipeline/MapBuilder.h"
#include "lsm/pipeline/PrefetchingSource.h"
#include "lsm/pipeline/RawlogSource.h"
#include "lsm/pose/PoseEstimator.h"
#include "lsm/stereo/GroundCalibration.h"

namespace fs = std::filesystem;

namespace lsm::pipeline
{
void parseFrameRange(const std::string& text, int& first, int& last)
{
	const auto colon = text.find(':');
	auto num = [&](const std::string& s, int def) {
		if (s.empty()) return def;
		size_t used = 0;
		int v = -1;
		try
		{
			v = std::stoi(s, &used);
		}
		catch (const std::exception&)
		{
			used = 0;
		}
		if (used != s.size() || v < 0) throw std::invalid_argument("--frames '" + text + "': expected A:B with whole numbers >= 0");
		return v;
	};
	if (colon == std::string::npos) throw std::invalid_argument("--frames '" + text + "': expected A:B (e.g. 0:100, 50:, :200)");
	first = num(text.substr(0, colon), 0);
	last = num(text.substr(colon + 1), -1);
	if (last >= 0 && last <= first) throw std::invalid_argument("--frames '" + text + "': B must be greater than A");
}

namespace
{
/** One line on the [camera_calibration] verdict; a warning when the floor disagrees with the
 * recorded mounting and nothing was corrected. */
void printCameraCalibration(const stereo::GroundCalibrationResult& c, std::ostream& out, std::ostream& err)
{
	std::ostringstream line;
	line << std::fixed << std::showpos << std::setprecision(2) << "camera mounting against the floor of the first " << std::noshowpos << c.frames << " frames ("
		 << c.frames_fitted << " fitted): pitch " << std::showpos << c.pitch_deg << " deg, roll " << c.roll_deg << " deg, height " << std::setprecision(3) << c.dz_m
		 << " m; " << c.reason << " ([camera_calibration] mode " << c.mode << ")";
	out << "lsm-build: " << line.str() << "\n";
	if (!c.applied && c.reason.rfind("within the dead band", 0) != 0 && c.frames_fitted > 0)
		err << "lsm-build: WARNING: the recorded cameraPose may be off: " << line.str() << "\n";
}

/** The stereo frames, counted up front (images are external, so this is quick) for progress, the
 * frame range and the "no stereo" error; and whether their images are stored externally. */
struct StereoCount
{
	int frames = 0;
	bool external_images = false;
	bool laser = false, odometry = false;  //!< the pose sources [pose] would use
	std::string truncation;	 //!< why the rawlog ended early ("" = it did not)
};

StereoCount countStereo(const std::string& rawlog, const pose::PoseEstimator::Parameters& pp, const MapBuilder::Parameters& bp)
{
	RawlogSource src(rawlog);
	StereoCount c;
	while (auto o = src.next())
		if (const auto st = std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(o))
		{
			if (!bp.usesStereoLabel(st->sensorLabel)) continue;	// frames are counted among the camera's own
			// (absolute external paths need no images folder)
			c.external_images |= st->imageLeft.isExternallyStored() && !fs::path(st->imageLeft.getExternalStorageFile()).is_absolute();
			++c.frames;
		}
		else if (std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o))
			c.laser |= pp.usesLaserLabel(o->sensorLabel);
		else if (std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(o))
			c.odometry |= pp.usesOdometryLabel(o->sensorLabel);
	if (src.truncated()) c.truncation = src.problem();
	return c;
}

/** The ground truth of --gt, loaded (and so checked) before the first frame, not after the whole run. */
SafetyMapData loadGroundTruth(const std::string& dir)
{
	if (!fs::is_directory(dir)) throw std::runtime_error("ground-truth folder '" + dir + "' does not exist");
	if (!fs::exists(fs::path(dir) / "safety_map.yaml"))
		throw std::runtime_error("ground-truth folder '" + dir + "' has no safety_map.yaml (lsm-sim writes it into <out>/gt/)");
	// Every layer its yaml names must load (the visible layer is optional, as lsm-eval has it).
	try
	{
		return readSafetyMap(dir);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error("ground-truth folder '" + dir + "': " + e.what());
	}
}

/** lsm-build's sections; a section not among them is a typo that would be ignored silently. */
void checkSections(const mrpt::config::CConfigFileBase& cfg, const std::string& file)
{
	std::vector<std::string> known = {"build", "stereo_rectify", "stereo_cs", "stereo_ss", "stereo_points", "safety", "safety_ss",
									  "motion", "pose", "pose_degeneracy", "MetricMaps", "camera_calibration"};
	const std::string initial = cfg.read_string("stereo_ss", "initial_section", "");
	if (!initial.empty()) known.push_back(initial);	 // SS's initial matcher may have a section of its own
	// MRPT's ICP-SLAM and map blocks; stereo_* (other matchers' sections, e.g. for lsm-eval disparity)
	const std::string section = firstUnknownSection(cfg, known, {"pose_icp_", "MetricMaps_", "stereo_"});
	if (section.empty()) return;
	std::string list;
	for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
	throw std::runtime_error("config '" + file + "': unknown section [" + section + "] (known: " + list + ", pose_icp_*, MetricMaps_*, stereo_*)");
}

mrpt::config::CConfigFileMemory loadConfig(const BuildOptions& opt)
{
	if (!fs::exists(opt.config)) throw std::runtime_error("config file '" + opt.config + "' does not exist");
	mrpt::config::CConfigFileMemory cfg(readIniText(opt.config));
	checkSections(cfg, opt.config);
	applyConfigOverrides(cfg, opt.overrides, "config '" + opt.config + "'");
	if (!opt.frames.empty())
	{
		int a = 0, b = -1;
		parseFrameRange(opt.frames, a, b);
		cfg.write("build", "first_frame", a);
		cfg.write("build", "last_frame", b);
	}
	if (!opt.method.empty())
	{
		static const std::vector<std::string> methods = {"cs", "ss", "md", "cs+md", "ss+md"};
		if (std::find(methods.begin(), methods.end(), opt.method) == methods.end())
			throw std::invalid_argument("--method '" + opt.method + "': not one of cs, ss, md, cs+md, ss+md");
		cfg.write("build", "method", opt.method);
	}
	return mrpt::config::CConfigFileMemory(cfg.getContent());  // re-parse: trims MRPT's padded keys
}
}  // namespace

int runBuildApp(const BuildOptions& opt, std::ostream& out, std::ostream& err)
{
	const auto t0 = std::chrono::steady_clock::now();
	const auto cfg = loadConfig(opt);
	std::optional<SafetyMapData> gt;
	if (!opt.gt_dir.empty()) gt = loadGroundTruth(opt.gt_dir);
	MapBuilder mb(cfg);
	const StereoCount count = countStereo(opt.rawlog, mb.poseEstimator().parameters(), mb.parameters());
	const int total = count.frames;
	if (total == 0 && !count.truncation.empty())
		throw std::runtime_error("rawlog '" + opt.rawlog + "' ends before its first stereo observation (" + count.truncation + ")");
	if (total == 0 && !mb.parameters().stereo_label.empty())
		throw std::runtime_error("rawlog '" + opt.rawlog + "' has no stereo observations labelled '" + mb.parameters().stereo_label + "' ([build] stereo_label)");
	if (total == 0) throw std::runtime_error("rawlog '" + opt.rawlog + "' has no stereo observations (CObservationStereoImages)");
	// Without laser and odometry, the error (or the trajectory_file fallback) now, not after the run.
	pose::PoseEstimator::resolveSources(mb.poseEstimator().parameters(), count.laser, count.odometry);
	const std::string images_dir = RawlogWriter::imagesDirFor(opt.rawlog);
	if (count.external_images && !fs::is_directory(images_dir))
		throw std::runtime_error("rawlog '" + opt.rawlog + "' stores its images externally, but their folder '" + images_dir +
								 "' does not exist (copy it beside the rawlog)");
	// The frame range, against the frames the rawlog has.
	const auto& bp = mb.parameters();
	const int range_first = bp.first_frame, range_end = bp.last_frame < 0 ? total : std::min(bp.last_frame, total);
	if (range_first >= total)
		throw std::runtime_error("frames " + std::to_string(bp.first_frame) + ":" + (bp.last_frame < 0 ? std::string() : std::to_string(bp.last_frame)) +
								 " ([build] first_frame / --frames): rawlog '" + opt.rawlog + "' has " + std::to_string(total) + " stereo frames (0.." +
								 std::to_string(total - 1) + ")");
	if (bp.last_frame > total)
		err << "lsm-build: WARNING: frames " << bp.first_frame << ":" << bp.last_frame << " end past the rawlog's " << total << " stereo frames: processing "
			<< range_first << ":" << range_end << "\n";
	const int range_frames = range_end - range_first;
	const bool whole = range_frames == total;
	ensureWritableDirectory(opt.out_dir);
	out << "lsm-build: rawlog " << opt.rawlog << " (" << total << " stereo frames";
	if (!whole) out << ", processing " << range_first << ":" << range_end;
	out << "), config " << opt.config << ", method " << bp.method << "\n";
	if (opt.overlays) mb.setOverlayDir((fs::path(opt.out_dir) / "overlays").string());
	mb.setFrameCallback([&](int frame, double, const mrpt::poses::CPose3D&) {
		const int done = mb.framesProcessed();
		if (opt.quiet || (done % 25 != 0 && frame != range_end - 1)) return;
		const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		const auto flags = out.flags();
		const auto precision = out.precision();
		out << "  frame " << frame + 1 << "/" << total;
		if (!whole) out << " (" << done << "/" << range_frames << " of the range)";
		out << "  " << std::fixed << std::setprecision(1) << done / std::max(el, 1e-9) << " frames/s  ETA " << std::setprecision(0)
			<< std::max(0, range_end - frame - 1) * el / std::max(done, 1) << " s" << std::endl;
		out.flags(flags), out.precision(precision);
	});
	RawlogSource src(opt.rawlog);
	std::string frame_error;
	{
		// Decodes the images of the next frames while this one is processed; only of the frames the
		// builder will process (the predicate sees the stereo observations in file order).
		PrefetchingSource ahead(src, 4, [&bp, used = 0](const mrpt::obs::CObservationStereoImages& st) mutable {
			return bp.usesStereoLabel(st.sensorLabel) && bp.processesFrame(used++);
		});
		try
		{
			while (auto o = ahead.next()) mb.process(o);
			mb.finish();
		}
		catch (const FrameError& e)
		{
			frame_error = e.what();
		}
	}  // the reader thread has stopped: src's truncation state is final
	if (src.truncated()) err << "lsm-build: WARNING: " << src.problem() << "; processed what was there\n";
	for (const auto& w : mb.poseEstimator().warnings()) err << "lsm-build: WARNING: " << w << "\n";
	if (const auto* c = mb.cameraCalibration()) printCameraCalibration(*c, out, err);
	mb.writeOutputs(opt.out_dir);
	const BuildReport report(mb, opt, src, frame_error, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
							 cfg.getContent(), gt ? &*gt : nullptr);
	report.write(opt.out_dir, out);
	if (mb.maxDisparityPx() > 0)
	{
		std::ostringstream depth;
		depth << std::fixed << std::setprecision(2) << mb.nearestDepthM();
		out << "lsm-build: stereo searched disparities up to " << std::lround(mb.maxDisparityPx()) << " px: nearest depth measured " << depth.str()
			<< " m ([stereo_cs] num_disparities, min_depth_m)\n";
	}
	out << "lsm-build: " << mb.framesProcessed() << " frames processed; outputs in " << opt.out_dir
		<< " (safety_map.png, labels.png, report.json, scene.3Dscene)\n";
	if (!frame_error.empty())
	{
		err << "lsm-build: error: " << frame_error << " (outputs up to that frame were written)\n";
		return 1;
	}
	return 0;
}
}  // namespace lsm::pipeline

#include "lsm/pipeline/BuildApp.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <stdexcept>

#include "BuildReport.h"
#include "lsm/core/FileUtils.h"
#include "lsm/pipeline/MapBuilder.h"
#include "lsm/pipeline/PrefetchingSource.h"
#include "lsm/pipeline/RawlogSource.h"
#include "lsm/pose/PoseEstimator.h"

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
/** Counts the stereo frames up front (images are external, so this is quick) for progress and
 * for the "no stereo" error. */
int countStereo(const std::string& rawlog)
{
	RawlogSource src(rawlog);
	int n = 0;
	while (auto o = src.next()) n += std::dynamic_pointer_cast<mrpt::obs::CObservationStereoImages>(o) != nullptr;
	return n;
}

mrpt::config::CConfigFileMemory loadConfig(const BuildOptions& opt)
{
	if (!fs::exists(opt.config)) throw std::runtime_error("config file '" + opt.config + "' does not exist");
	mrpt::config::CConfigFileMemory cfg(readTextFile(opt.config));
	if (!opt.frames.empty())
	{
		int a = 0, b = -1;
		parseFrameRange(opt.frames, a, b);
		cfg.write("build", "first_frame", a);
		cfg.write("build", "last_frame", b);
	}
	if (!opt.method.empty()) cfg.write("build", "method", opt.method);
	return mrpt::config::CConfigFileMemory(cfg.getContent());  // re-parse: trims MRPT's padded keys
}
}  // namespace

int runBuildApp(const BuildOptions& opt, std::ostream& out, std::ostream& err)
{
	const auto t0 = std::chrono::steady_clock::now();
	const auto cfg = loadConfig(opt);
	if (!opt.gt_dir.empty() && !fs::exists(fs::path(opt.gt_dir) / "safety_map.yaml"))
		throw std::runtime_error("ground-truth folder '" + opt.gt_dir + "' has no safety_map.yaml");
	ensureWritableDirectory(opt.out_dir);
	MapBuilder mb(cfg);
	const int total = countStereo(opt.rawlog);
	if (total == 0) throw std::runtime_error("rawlog '" + opt.rawlog + "' has no stereo observations (CObservationStereoImages)");
	out << "lsm-build: rawlog " << opt.rawlog << " (" << total << " stereo frames), config " << opt.config << ", method "
		<< mb.parameters().method << "\n";
	if (opt.overlays) mb.setOverlayDir((fs::path(opt.out_dir) / "overlays").string());
	mb.setFrameCallback([&](int frame, double, const mrpt::poses::CPose3D&) {
		const int done = mb.framesProcessed();
		if (opt.quiet || (done % 25 != 0 && frame != total - 1)) return;
		const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		out << "  frame " << frame + 1 << "/" << total << "  " << std::fixed << std::setprecision(1) << done / std::max(el, 1e-9)
			<< " frames/s  ETA " << std::setprecision(0) << (total - frame - 1) * el / std::max(done, 1) << " s" << std::endl;
	});
	RawlogSource src(opt.rawlog);
	if (!fs::is_directory(src.imagesDir()))
		err << "lsm-build: WARNING: images folder '" << src.imagesDir() << "' not found: externally stored images cannot be loaded\n";
	std::string frame_error;
	{
		// Decodes the images of the next frames while this one is processed; only of the frames the
		// builder will process (the predicate sees the stereo observations in file order).
		const auto& bp = mb.parameters();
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
	mb.writeOutputs(opt.out_dir);
	const BuildReport report(mb, opt, src, frame_error, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
							 cfg.getContent());
	report.write(opt.out_dir, out);
	if (mb.maxDisparityPx() > 0)
		out << "lsm-build: stereo searched disparities up to " << mb.maxDisparityPx() << " px: nearest depth measured " << std::fixed << std::setprecision(2)
			<< mb.nearestDepthM() << " m ([stereo_cs] num_disparities, min_depth_m)\n" << std::defaultfloat;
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

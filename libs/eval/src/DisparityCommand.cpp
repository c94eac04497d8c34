#include "DisparityCommand.h"

#include <mrpt/config/CConfigFileMemory.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/Params.h"
#include "lsm/stereo/DisparityAlgorithm.h"

namespace lsm::eval
{
namespace fs = std::filesystem;

namespace
{
std::string joined(const std::vector<std::string>& v, const char* sep = ", ")
{
	std::string s;
	for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
	return s;
}

std::string methodsText() { return joined(stereo::disparityAlgorithmNames()); }

/** Rethrows an evaluation error of `path` with the file's name in front. */
template <typename F>
auto namingFile(const std::string& path, F f)
{
	try
	{
		return f();
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error("'" + path + "': " + e.what());
	}
}
}  // namespace

DisparityCommand::DisparityCommand()
	: cmd_("lsm-eval disparity: disparity images vs ground truth. Middlebury v2 (--middlebury DIR: a scene folder or a "
		   "folder of scenes): bad-pixel rate (|err| > --threshold, a missing estimate is bad) in the nonocc, all and "
		   "disc masks, mean abs error and coverage. KITTI (--kitti-gt disp_occ [--kitti-gt-noc disp_noc]): D1 "
		   "(|err| > 3 px and > 5 %). Estimates come from files (--estimate) or from a matcher run here (--method "
		   "--config; methods registered now: " +
			   methodsText() + ").",
		   ' ', LSM_VERSION),
	  middlebury_("", "middlebury", "Middlebury v2 scene folder, or a folder of scene folders", false, "", "DIR", cmd_),
	  kitti_gt_("", "kitti-gt", "KITTI ground truth (16-bit PNG / 256, all pixels: disp_occ), a file or a folder of them", false, "", "PATH", cmd_),
	  kitti_noc_("", "kitti-gt-noc", "KITTI non-occluded ground truth (disp_noc), same form as --kitti-gt", false, "", "PATH", cmd_),
	  estimate_("", "estimate",
				"estimate file (16-bit PNG / 256 with 0 = invalid, 8-bit Middlebury PNG / scale, .pfm, .exr); for several "
				"scenes or images a folder of <name>.png|.pfm|.exr",
				false, "", "PATH", cmd_),
	  method_("", "method", "run this registered disparity method on every Middlebury scene (" + methodsText() + ")", false, "", "NAME", cmd_),
	  config_("", "config", ".ini with the method's section (with --method)", false, "", "FILE", cmd_),
	  section_("", "section", "the method's section (default: [stereo_<method>] if present, else [stereo_cs])", false, "", "NAME", cmd_),
	  set_("", "set", "override KEY=VALUE in the method's section, or SECTION/KEY=VALUE in another (repeatable)", false, "KEY=VALUE", cmd_),
	  scene_("", "scene", "only this scene (repeatable; default: every scene folder)", false, "NAME", cmd_),
	  config_ndisp_("", "config-ndisp", "keep the config's num_disparities (default: in every section that has it, each scene's ndisp rounded up to a multiple of 16)", cmd_),
	  threshold_("", "threshold", "Middlebury bad-pixel threshold [px] (default 1)", false, 1.0, "PX", cmd_),
	  repeat_("", "repeat", "run the method this many times per scene, time = median (default 1)", false, 1, "N", cmd_),
	  json_("", "json", "write the results as JSON to this file (written atomically)", false, "", "out.json", cmd_),
	  save_("", "save-disparity", "with --method: write each scene's disparity as <DIR>/<scene>.png (16-bit, value = d * 256, 0 = invalid)", false, "", "DIR",
			cmd_),
	  list_("", "list-methods", "print the registered disparity methods, one per line, and exit", cmd_)
{
	cmd_.setOutput(&output_);
}

bool DisparityCommand::parse(const std::vector<std::string>& args)
{
	if (!parseTclap(cmd_, args)) return false;
	if (list_.getValue()) return true;
	const auto fail = [](const std::string& m) { throw std::runtime_error("lsm-eval disparity: " + m + "; see 'lsm-eval disparity --help'"); };
	const bool mb = middlebury_.isSet(), kitti = kitti_gt_.isSet();
	if (mb == kitti) fail("give exactly one of --middlebury DIR or --kitti-gt PATH");
	if (kitti && method_.isSet()) fail("--method runs on Middlebury scenes only; give KITTI estimates with --estimate");
	if (kitti_noc_.isSet() && !kitti) fail("--kitti-gt-noc needs --kitti-gt");
	if (method_.isSet() == estimate_.isSet()) fail("give exactly one of --method NAME (run a matcher) or --estimate PATH");
	if (method_.isSet() && !config_.isSet()) fail("--method needs --config FILE");
	if (!method_.isSet() && (config_.isSet() || section_.isSet() || set_.isSet() || save_.isSet() || config_ndisp_.getValue()))
		fail("--config, --section, --set, --config-ndisp and --save-disparity go with --method");
	if (!(threshold_.getValue() > 0)) fail("--threshold must be > 0 px");
	if (repeat_.getValue() < 1) fail("--repeat must be >= 1");
	overrides();  // validates the --set syntax now
	eval_.params.bad_threshold_px = threshold_.getValue();
	return true;
}

std::vector<std::pair<std::string, std::string>> DisparityCommand::overrides()
{
	std::vector<std::pair<std::string, std::string>> out;
	for (const std::string& kv : set_.getValue())
	{
		const size_t eq = kv.find('=');
		if (eq == std::string::npos || eq == 0) throw std::runtime_error("lsm-eval disparity: --set '" + kv + "' is not KEY=VALUE");
		out.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
	}
	return out;
}

std::string DisparityCommand::matcherSection(const mrpt::config::CConfigFileBase& cfg)
{
	const std::string& file = config_.getValue();
	if (section_.isSet())
	{
		if (!cfg.sectionExists(section_.getValue())) throw std::runtime_error("'" + file + "' has no section [" + section_.getValue() + "]");
		return section_.getValue();
	}
	for (const std::string& s : {"stereo_" + method_.getValue(), std::string("stereo_cs")})
		if (cfg.sectionExists(s)) return s;
	throw std::runtime_error("'" + file + "' has neither [stereo_" + method_.getValue() + "] nor [stereo_cs]; name the method's section with --section");
}

std::string DisparityCommand::estimatePath(const std::string& name, bool single)
{
	const std::string& e = estimate_.getValue();
	if (single && !fs::is_directory(e)) return e;
	if (!fs::is_directory(e)) throw std::runtime_error("--estimate '" + e + "' must be a folder of <name>.png|.pfm|.exr for several scenes or images");
	for (const char* ext : {".png", ".pfm", ".exr"})
		if (fs::exists(fs::path(e) / (name + ext))) return (fs::path(e) / (name + ext)).string();
	throw std::runtime_error("estimate folder '" + e + "' has no " + name + ".png, " + name + ".pfm or " + name + ".exr");
}

std::string DisparityCommand::sourceText()
{
	if (!method_.isSet()) return "estimates from '" + estimate_.getValue() + "'";
	std::string s = "method " + method_.getValue() + " ([" + section_used_ + "] of " + config_.getValue() + "; num_disparities: " +
					(config_ndisp_.getValue() ? "the config's" : "scene ndisp rounded up to 16");
	if (set_.isSet()) s += "; --set " + joined(set_.getValue(), " --set ");
	return s + ")";
}

void DisparityCommand::run(std::ostream& out)
{
	if (list_.getValue())
	{
		for (const std::string& n : stereo::disparityAlgorithmNames()) out << n << "\n";
		out.flush();
		return;
	}
	if (middlebury_.isSet()) runMiddlebury(out);
	else runKitti(out);
	out.flush();
}

void DisparityCommand::runMiddlebury(std::ostream& out)
{
	std::vector<std::string> dirs = DisparityEvaluation::middleburySceneDirs(middlebury_.getValue());
	const bool single = dirs.size() == 1 && fs::exists(fs::path(middlebury_.getValue()) / "groundtruth.png");
	if (scene_.isSet())
	{
		std::vector<std::string> keep;
		for (const std::string& want : scene_.getValue())
		{
			bool found = false;
			for (const std::string& d : dirs)
				if (fs::path(d).filename() == want) keep.push_back(d), found = true;
			if (!found) throw std::runtime_error("--scene '" + want + "': no such scene folder in '" + middlebury_.getValue() + "'");
		}
		dirs = keep;
	}
	std::unique_ptr<mrpt::config::CConfigFileMemory> cfg;
	if (method_.isSet())
	{
		cfg = std::make_unique<mrpt::config::CConfigFileMemory>(readIniText(config_.getValue()));
		section_used_ = matcherSection(*cfg);
		if (save_.isSet()) ensureWritableDirectory(save_.getValue());
	}
	out << "lsm-eval disparity: Middlebury, " << dirs.size() << " scene(s), " << sourceText() << ", bad pixels: |err| > " << threshold_.getValue()
		<< " px (a missing estimate is bad)\n";
	std::vector<SceneRow> rows;
	for (const std::string& dir : dirs)
	{
		const MiddleburyScene scene = DisparityEvaluation::loadMiddleburyScene(dir, method_.isSet());
		SceneRow row;
		if (method_.isSet())
		{
			const auto sceneCfg = DisparityEvaluation::sceneConfig(*cfg, section_used_, config_ndisp_.getValue() ? 0 : scene.ndisp, overrides());
			const auto alg = stereo::createDisparityAlgorithm(method_.getValue(), *sceneCfg, section_used_);
			cv::Mat d;
			row.run = eval_.runMiddlebury(*alg, scene, repeat_.getValue(), &d);
			row.time_ms = row.run.time_ms;
			if (save_.isSet()) DisparityEvaluation::writeDisparityPng((fs::path(save_.getValue()) / (scene.name + ".png")).string(), d);
		}
		else
		{
			const std::string path = estimatePath(scene.name, single);
			const cv::Mat est = DisparityEvaluation::readDisparity(path, scene.scale);
			row.run.scene = scene.name;
			row.run.width = scene.gt_px.cols, row.run.height = scene.gt_px.rows, row.run.ndisp = scene.ndisp;
			row.run.scores = namingFile(path, [&] { return eval_.scoreMiddlebury(est, scene); });
		}
		rows.push_back(row);
	}
	printMiddlebury(out, rows);
	if (json_.isSet())
	{
		writeMiddleburyJson(rows);
		out << "wrote JSON: " << json_.getValue() << "\n";
	}
	if (save_.isSet()) out << "wrote disparities: " << save_.getValue() << "/<scene>.png\n";
}

void DisparityCommand::runKitti(std::ostream& out)
{
	const std::string& gt = kitti_gt_.getValue();
	std::vector<std::string> names;	// file names in the ground-truth folder, or the one file
	const bool single = !fs::is_directory(gt);
	if (single) names.push_back(gt);
	else
	{
		for (const auto& e : fs::directory_iterator(gt))
			if (e.path().extension() == ".png") names.push_back(e.path().filename().string());
		std::sort(names.begin(), names.end());
		if (names.empty()) throw std::runtime_error("KITTI ground-truth folder '" + gt + "' has no .png file");
	}
	out << "lsm-eval disparity: KITTI, " << names.size() << " image(s), " << sourceText() << ", D1: |err| > " << eval_.params.d1_abs_px << " px and > "
		<< 100 * eval_.params.d1_rel << " % of d_gt (a missing estimate is bad)\n";
	std::vector<KittiRow> rows;
	for (const std::string& n : names)
	{
		const std::string gtPath = single ? gt : (fs::path(gt) / n).string();
		const std::string stem = fs::path(n).stem().string();
		const cv::Mat occ = DisparityEvaluation::readKittiGroundTruth(gtPath);
		cv::Mat noc;
		if (kitti_noc_.isSet())
		{
			const std::string nocPath = single ? kitti_noc_.getValue() : (fs::path(kitti_noc_.getValue()) / n).string();
			noc = DisparityEvaluation::readKittiGroundTruth(nocPath);
			if (noc.size() != occ.size()) throw std::runtime_error("'" + nocPath + "' and '" + gtPath + "' differ in size");
		}
		const std::string estPath = estimatePath(stem, single);
		const cv::Mat est = DisparityEvaluation::readDisparity(estPath);
		KittiRow row{stem, occ.cols, occ.rows, {}};
		row.scores = namingFile(estPath, [&] { return eval_.scoreKitti(est, occ, noc); });
		rows.push_back(row);
	}
	printKitti(out, rows);
	if (json_.isSet())
	{
		writeKittiJson(rows);
		out << "wrote JSON: " << json_.getValue() << "\n";
	}
}

}  // namespace lsm::eval

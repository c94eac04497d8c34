#include "FigureCommand.h"

#include <filesystem>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/Trajectory.h"
#include "lsm/eval/CellReport.h"
#include "lsm/eval/SafetyFigure.h"

namespace fs = std::filesystem;

namespace lsm::eval
{
namespace
{
SafetyMapData loadMap(const std::string& dir, const std::string& role)
{
	try
	{
		if (!fs::is_directory(dir)) throw std::runtime_error("map folder '" + dir + "' does not exist");
		return readSafetyMap(dir);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(role + ": " + e.what());
	}
}

/** Panel name of a map: its `method` from safety_map.yaml, else the folder name. */
std::string defaultName(const std::string& dir, const SafetyMapData& m)
{
	return m.method.empty() || m.method == "unknown" ? CellReport::defaultRunName(dir) : m.method;
}
}  // namespace

FigureCommand::FigureCommand()
	: cmd_("lsm-eval figure: one PNG in the style of the 2008 paper's Fig. 5: the ground-truth safety map beside "
		   "the given maps, each resampled onto the ground truth's grid (the cell containing each ground-truth "
		   "cell's centre), in the colours of safety_map.png (white ground, amber-tinted ramps, black above ground, "
		   "dark grey below ground, mid grey drop-off edge, light grey unknown), with the robot path "
		   "(GTDIR/trajectory.tum, red) and the ground truth's drop-offs (GTDIR/dropoffs.json, blue ids) drawn "
		   "in every panel when those files exist.",
		   ' ', LSM_VERSION),
	  gt_("", "gt", "ground-truth map folder (lsm-sim's gt/)", true, "", "GTDIR", cmd_),
	  map_("", "map", "safety map folder (safety_map.yaml + labels.png); once per panel, left to right", true, "DIR", cmd_),
	  name_("", "name", "title of a map panel (default: the map's method, else its folder name); once per --map or none",
			false, "NAME", cmd_),
	  out_("", "out", "output PNG (written atomically)", true, "", "FILE.png", cmd_),
	  crop_("", "crop-visible", "crop to the bounding box of the ground truth's visible cells (visible.png) and the path, plus --margin",
			cmd_, false),
	  legend_("", "legend", "add a colour key below the panels", cmd_, false),
	  margin_("", "margin", "margin around the visible box with --crop-visible [m]", false, 0.5, "M", cmd_),
	  scale_("", "px-per-cell", "pixels per cell side, 2..64; 0 = auto (>= 2, about 320 px for the longer side, at most 16)",
			 false, 0, "N", cmd_)
{
	cmd_.setOutput(&output_);
}

bool FigureCommand::parse(const std::vector<std::string>& args)
{
	if (!parseTclap(cmd_, args)) return false;
	const size_t nMap = map_.getValue().size(), nName = name_.getValue().size();
	if (nName != 0 && nName != nMap)
		throw std::runtime_error("lsm-eval figure: got " + std::to_string(nName) + " --name(s) for " + std::to_string(nMap) +
								 " --map(s); give one --name per --map or none");
	const std::string ext = fs::path(out_.getValue()).extension().string();
	if (ext != ".png" && ext != ".PNG")
		throw std::runtime_error("lsm-eval figure: --out '" + out_.getValue() + "' must end in .png");
	SafetyFigure::Parameters p;
	p.px_per_cell = scale_.getValue();
	p.margin_m = margin_.getValue();
	try
	{
		p.validate();
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error(std::string("lsm-eval figure: ") + e.what() + " (--px-per-cell / --margin)");
	}
	return true;
}

void FigureCommand::run(std::ostream& out)
{
	const std::string gtDir = gt_.getValue();
	SafetyFigure fig(loadMap(gtDir, "ground truth"));
	const std::vector<std::string>& maps = map_.getValue();
	for (size_t i = 0; i < maps.size(); ++i)
	{
		const SafetyMapData m = loadMap(maps[i], "map " + std::to_string(i + 1));
		const std::string name = name_.getValue().empty() ? defaultName(maps[i], m) : name_.getValue()[i];
		fig.addMap(name, m);
	}
	const fs::path gt(gtDir);
	const std::string tumPath = (gt / "trajectory.tum").string(), dropPath = (gt / "dropoffs.json").string();
	size_t nPath = 0, nDrops = 0;
	if (fs::exists(tumPath))
	{
		std::vector<std::pair<double, double>> xy;
		for (const TimedPose& tp : readTum(tumPath)) xy.emplace_back(tp.pose.x(), tp.pose.y());
		nPath = xy.size();
		fig.setPath(std::move(xy));
	}
	if (fs::exists(dropPath))
	{
		auto d = SafetyFigure::readDropOffs(dropPath);
		nDrops = d.size();
		fig.setDropOffs(std::move(d));
	}
	SafetyFigure::Parameters p;
	p.px_per_cell = scale_.getValue();
	p.crop_visible = crop_.getValue();
	p.legend = legend_.getValue();
	p.margin_m = margin_.getValue();
	SafetyFigure::Layout l;
	cv::Mat img;
	try
	{
		img = fig.render(p, &l);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error("ground truth '" + gtDir + "': " + e.what());
	}
	const fs::path outDir = fs::path(out_.getValue()).parent_path();
	if (!outDir.empty()) ensureWritableDirectory(outDir.string());
	SafetyFigure::writePng(out_.getValue(), img);
	out << "lsm-eval figure: wrote " << out_.getValue() << ": " << img.cols << "x" << img.rows << " px, "
		<< fig.panelCount() << " panels, " << l.cols << "x" << l.rows << " cells from (" << l.crop_ix << ", " << l.crop_iy
		<< ") at " << l.px_per_cell << " px per cell; path " << nPath << " poses, " << nDrops << " drop-off(s)\n";
	out.flush();
}

}  // namespace lsm::eval

#include "CellsCommand.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "lsm/eval/CellReport.h"

namespace lsm::eval
{
namespace
{
std::string fmt(const char* f, double a, double b = 0, double c = 0)
{
	char buf[128];
	std::snprintf(buf, sizeof(buf), f, a, b, c);
	return buf;
}

std::string describeGrid(const SafetyMapData& m)
{
	const GridGeometry& g = m.geom;
	return std::to_string(g.width) + "x" + std::to_string(g.height) + " cells of " + fmt("%.3f m", g.resolution_m) +
		   ", origin " + fmt("(%.3f, %.3f) m", g.origin_x_m, g.origin_y_m) + ", method " + m.method + ", " +
		   std::to_string(m.frames) + " frames";
}

std::string describeVisible(const SafetyMapData& gt)
{
	if (gt.visible.empty()) return "no visible layer: every labelled cell is scored";
	size_t n = 0;
	for (const uint8_t v : gt.visible) n += v ? 1 : 0;
	return "visible layer: " + std::to_string(n) + " cells";
}

/** Notes on how the two grids were aligned (CellEvaluation.h). */
void printAlignmentNotes(std::ostream& out, const SafetyMapData& map, const SafetyMapData& gt)
{
	const double rm = map.geom.resolution_m, rg = gt.geom.resolution_m;
	if (std::abs(rm - rg) > 1e-9 * rg)
	{
		out << "  note: resolutions differ (map " << fmt("%.3f", rm) << " m, ground truth " << fmt("%.3f", rg)
			<< " m): each ground-truth cell takes the map cell containing its centre (nearest-cell lookup)\n";
		return;
	}
	const auto offCell = [rg](double d) {
		const double cells = d / rg;
		return std::abs(cells - std::round(cells)) > 1e-6;
	};
	if (offCell(map.geom.origin_x_m - gt.geom.origin_x_m) || offCell(map.geom.origin_y_m - gt.geom.origin_y_m))
		out << "  note: origins differ by a fraction of a cell: each ground-truth cell takes the map cell containing its centre\n";
}

void printRun(std::ostream& out, const CellRun& r, const SafetyMapData& map, const SafetyMapData& gt)
{
	const CellEvaluation& e = r.eval;
	out << "run '" << r.name << "':\n"
		<< "  map          " << r.map_dir << ": " << describeGrid(map) << "\n"
		<< "  ground truth " << r.gt_dir << ": " << describeGrid(gt) << "; " << describeVisible(gt) << "\n"
		<< "  scored " << e.confusion.total() << " cells (skipped " << e.skipped_not_visible << " not visible, "
		<< e.skipped_truth_unknown << " UNKNOWN in the ground truth); " << e.outside_map
		<< " scored cells outside the map (counted as predicted UNKNOWN)\n";
	printAlignmentNotes(out, map, gt);
}
}  // namespace

CellsCommand::CellsCommand()
	: cmd_("lsm-eval cells: safety map(s) vs ground-truth map(s), per cell: the 2008 paper's Table II "
		   "(TP TN FP FN PR RC) plus coverage and 5x5 confusion matrices. A map folder holds safety_map.yaml + "
		   "labels.png (lsm-build --out, lsm-sim ground truth). The i-th --gt pairs with the i-th --map.",
		   ' ', LSM_VERSION),
	  gt_("", "gt", "ground-truth map folder (with visible.png: only visible cells are scored); once per run", true,
		  "GTDIR", cmd_),
	  map_("", "map", "predicted safety map folder; once per run, same order as --gt", true, "MAPDIR", cmd_),
	  name_("", "name", "column name of a run in the table (default: the map folder's name); once per run", false,
			"NAME", cmd_),
	  json_("", "json", "write the metrics as JSON to this file (written atomically)", false, "", "out.json", cmd_)
{
	cmd_.setOutput(&output_);
}

bool CellsCommand::parse(const std::vector<std::string>& args)
{
	if (!parseTclap(cmd_, args)) return false;
	const size_t nGt = gt_.getValue().size(), nMap = map_.getValue().size();
	if (nGt != nMap)
		throw std::runtime_error("lsm-eval cells: got " + std::to_string(nGt) + " --gt folder(s) but " +
								 std::to_string(nMap) + " --map folder(s); give one --gt per --map, in the same order");
	const size_t nName = name_.getValue().size();
	if (nName != 0 && nName != nMap)
		throw std::runtime_error("lsm-eval cells: got " + std::to_string(nName) + " --name(s) for " + std::to_string(nMap) +
								 " run(s); give one --name per run or none");
	return true;
}

std::vector<std::string> CellsCommand::runNames()
{
	if (!name_.getValue().empty()) return name_.getValue();
	std::vector<std::string> names;
	for (const std::string& d : map_.getValue()) names.push_back(CellReport::defaultRunName(d));
	return names;
}

const SafetyMapData& CellsCommand::load(const std::string& dir, const std::string& role)
{
	const auto it = cache_.find(dir);
	if (it != cache_.end()) return it->second;
	try
	{
		if (!std::filesystem::is_directory(dir)) throw std::runtime_error("map folder '" + dir + "' does not exist");
		return cache_.emplace(dir, readSafetyMap(dir)).first->second;
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(role + ": " + e.what());
	}
}

void CellsCommand::run(std::ostream& out)
{
	const std::vector<std::string>& gts = gt_.getValue();
	const std::vector<std::string>& maps = map_.getValue();
	const std::vector<std::string> names = runNames();
	out << "lsm-eval cells: " << maps.size() << " run(s)\n";
	CellReport report;
	for (size_t i = 0; i < maps.size(); ++i)
	{
		const SafetyMapData& gt = load(gts[i], "ground truth of run '" + names[i] + "'");
		const SafetyMapData& map = load(maps[i], "map of run '" + names[i] + "'");
		CellRun r{names[i], maps[i], gts[i], evaluateCells(map, gt)};
		printRun(out, r, map, gt);
		report.add(std::move(r));
	}
	out << "\n" << report.tableText() << "\n" << report.confusionText();
	if (json_.isSet())
	{
		report.writeJson(json_.getValue());
		out << "\nwrote JSON: " << json_.getValue() << "\n";
	}
	out.flush();
}

}  // namespace lsm::eval

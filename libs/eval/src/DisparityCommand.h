#pragma once
/** @file DisparityCommand.h  (private) `lsm-eval disparity`: disparity images vs Middlebury / KITTI
 * ground truth, from files or from a matcher run here (lsm::stereo::createDisparityAlgorithm). */
#include <optional>

#include "ISubcommand.h"
#include "lsm/eval/DisparityEvaluation.h"

namespace lsm::eval
{
class DisparityCommand : public ISubcommand
{
   public:
	DisparityCommand();
	bool parse(const std::vector<std::string>& args) override;
	void run(std::ostream& out) override;

   private:
	/** One scored Middlebury scene (time_ms empty for estimate files). */
	struct SceneRow
	{
		MiddleburyRun run;
		std::optional<double> time_ms;
	};
	/** One scored KITTI image. */
	struct KittiRow
	{
		std::string name;
		int width = 0, height = 0;
		KittiScores scores;
	};

	void runMiddlebury(std::ostream& out);
	void runKitti(std::ostream& out);
	/** --method: the matcher's .ini section: --section, else [stereo_<method>], else [stereo_cs]. */
	std::string matcherSection(const mrpt::config::CConfigFileBase& cfg);
	std::vector<std::pair<std::string, std::string>> overrides();
	/** The estimate file of a scene: --estimate itself (one scene) or <dir>/<name>.{png,pfm,exr}. */
	std::string estimatePath(const std::string& name, bool single);
	std::string sourceText();
	void printMiddlebury(std::ostream& out, const std::vector<SceneRow>& rows);
	void writeMiddleburyJson(const std::vector<SceneRow>& rows);
	void printKitti(std::ostream& out, const std::vector<KittiRow>& rows);
	void writeKittiJson(const std::vector<KittiRow>& rows);

	ThrowingTclapOutput output_;
	TCLAP::CmdLine cmd_;
	TCLAP::ValueArg<std::string> middlebury_;
	TCLAP::ValueArg<std::string> kitti_gt_;
	TCLAP::ValueArg<std::string> kitti_noc_;
	TCLAP::ValueArg<std::string> estimate_;
	TCLAP::ValueArg<std::string> method_;
	TCLAP::ValueArg<std::string> config_;
	TCLAP::ValueArg<std::string> section_;
	TCLAP::MultiArg<std::string> set_;
	TCLAP::MultiArg<std::string> scene_;
	TCLAP::SwitchArg config_ndisp_;
	TCLAP::ValueArg<double> threshold_;
	TCLAP::ValueArg<int> repeat_;
	TCLAP::ValueArg<std::string> json_;
	TCLAP::ValueArg<std::string> save_;
	TCLAP::SwitchArg list_;
	DisparityEvaluation eval_;
	std::string section_used_;
};

}  // namespace lsm::eval

#pragma once
/** @file CellsCommand.h  (private) `lsm-eval cells`: safety maps vs ground truth, per cell. */
#include <map>

#include "ISubcommand.h"
#include "lsm/core/SafetyMapFiles.h"

namespace lsm::eval
{
class CellsCommand : public ISubcommand
{
   public:
	CellsCommand();
	bool parse(const std::vector<std::string>& args) override;
	void run(std::ostream& out) override;

   private:
	/** Reads a map folder once (a ground truth shared by several runs is read once). */
	const SafetyMapData& load(const std::string& dir, const std::string& role);
	std::vector<std::string> runNames();

	ThrowingTclapOutput output_;
	TCLAP::CmdLine cmd_;
	TCLAP::MultiArg<std::string> gt_;
	TCLAP::MultiArg<std::string> map_;
	TCLAP::MultiArg<std::string> name_;
	TCLAP::ValueArg<std::string> json_;
	std::map<std::string, SafetyMapData> cache_;
};

}  // namespace lsm::eval

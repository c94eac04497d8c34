#pragma once
/** @file FigureCommand.h  (private) `lsm-eval figure`: ground truth beside safety maps, Fig. 5 style. */
#include "ISubcommand.h"

namespace lsm::eval
{
class FigureCommand : public ISubcommand
{
   public:
	FigureCommand();
	bool parse(const std::vector<std::string>& args) override;
	void run(std::ostream& out) override;

   private:
	ThrowingTclapOutput output_;
	TCLAP::CmdLine cmd_;
	TCLAP::ValueArg<std::string> gt_;
	TCLAP::MultiArg<std::string> map_;
	TCLAP::MultiArg<std::string> name_;
	TCLAP::ValueArg<std::string> out_;
	TCLAP::SwitchArg crop_;
	TCLAP::SwitchArg legend_;
	TCLAP::ValueArg<double> margin_;
	TCLAP::ValueArg<int> scale_;
};

}  // namespace lsm::eval

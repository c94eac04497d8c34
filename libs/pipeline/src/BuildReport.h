#pragma once
// Private: report.json of a build and the Table II print-out when ground truth is given.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "lsm/pipeline/BuildApp.h"

namespace lsm
{
struct SafetyMapData;
}
namespace lsm::pipeline
{
class MapBuilder;
class RawlogSource;

class BuildReport
{
   public:
	/** `gt`: the ground truth of opt.gt_dir, loaded by the caller (nullptr without --gt). */
	BuildReport(const MapBuilder& mb, const BuildOptions& opt, const RawlogSource& src, const std::string& frame_error, double seconds,
				const std::string& config_text, const SafetyMapData* gt);
	/** Writes <dir>/report.json atomically; prints Table II and the pose error when ground truth was given. */
	void write(const std::string& dir, std::ostream& out) const;

   private:
	void addTiming(const MapBuilder& mb);
	void addGroundTruth(const MapBuilder& mb, const BuildOptions& opt, SafetyMapData gt);
	nlohmann::json j_;
	std::string table_;
};

}  // namespace lsm::pipeline

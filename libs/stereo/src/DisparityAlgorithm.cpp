#include "lsm/stereo/DisparityAlgorithm.h"

#include <mrpt/config/CConfigFileBase.h>

#include <map>
#include <mutex>

#include "lsm/core/Params.h"
#include "lsm/stereo/CorrelationStereo.h"
#include "lsm/stereo/SegmentationStereo.h"

namespace lsm::stereo
{
namespace
{
std::unique_ptr<DisparityAlgorithm> createCorrelation(CorrelationStereo::Matcher m, const mrpt::config::CConfigFileBase& cfg,
													  const std::string& section)
{
	CorrelationStereo::Parameters p;
	p.loadFromConfigFile(cfg, section);
	return std::make_unique<CorrelationStereo>(m, p);
}

/** The method table; built-in methods are added on first use (new built-ins go here). */
struct Registry
{
	std::mutex mutex;
	std::map<std::string, DisparityAlgorithmCreator> creators;

	Registry()
	{
		creators["bm"] = [](const auto& cfg, const auto& s) { return createCorrelation(CorrelationStereo::Matcher::BM, cfg, s); };
		creators["sgbm"] = [](const auto& cfg, const auto& s) { return createCorrelation(CorrelationStereo::Matcher::SGBM, cfg, s); };
		creators["ss"] = [](const auto& cfg, const auto& s) { return createSegmentationStereo(cfg, s); };
	}
	static Registry& instance()
	{
		static Registry r;
		return r;
	}
};

std::string joinNames(const std::vector<std::string>& names)
{
	std::string s;
	for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
	return s;
}
}  // namespace

void registerDisparityAlgorithm(const std::string& method, DisparityAlgorithmCreator creator)
{
	auto& r = Registry::instance();
	const std::lock_guard<std::mutex> lock(r.mutex);
	r.creators[method] = std::move(creator);
}

std::vector<std::string> disparityAlgorithmNames()
{
	auto& r = Registry::instance();
	const std::lock_guard<std::mutex> lock(r.mutex);
	std::vector<std::string> names;
	for (const auto& kv : r.creators) names.push_back(kv.first);
	return names;
}

std::unique_ptr<DisparityAlgorithm> createDisparityAlgorithm(const std::string& method, const mrpt::config::CConfigFileBase& cfg,
															 const std::string& section)
{
	if (cfg.keyExists(section, "method"))
	{
		std::string inFile;
		loadValue(cfg, section, "method", inFile);
		if (inFile != method) throwConfigError(section, "method", "is '" + inFile + "' but method '" + method + "' was requested");
	}
	DisparityAlgorithmCreator creator;
	{
		auto& r = Registry::instance();
		const std::lock_guard<std::mutex> lock(r.mutex);
		const auto it = r.creators.find(method);
		if (it != r.creators.end()) creator = it->second;
	}
	if (!creator) throwConfigError(section, "method", "unknown disparity method '" + method + "' (known: " + joinNames(disparityAlgorithmNames()) + ")");
	return creator(cfg, section);
}

std::unique_ptr<DisparityAlgorithm> createDisparityAlgorithm(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	std::string method;
	loadValue(cfg, section, "method", method);
	if (method.empty()) throwConfigError(section, "method", "missing (known: " + joinNames(disparityAlgorithmNames()) + ")");
	return createDisparityAlgorithm(method, cfg, section);
}

}  // namespace lsm::stereo

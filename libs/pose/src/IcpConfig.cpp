#include "IcpConfig.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include <algorithm>

#include "lsm/core/Params.h"

namespace lsm::pose::detail
{
namespace
{
// CICP::TConfigParams::loadFromConfigFile() keys of MRPT 2.5 (angles in degrees under *_DEG).
const std::vector<std::string> kIcpNumeric = {"maxIterations",
											  "minAbsStep_trans",
											  "minAbsStep_rot",
											  "thresholdDist",
											  "thresholdAng_DEG",
											  "ALFA",
											  "smallestThresholdDist",
											  "covariance_varPoints",
											  "ransac_minSetSize",
											  "ransac_maxSetSize",
											  "ransac_nSimulations",
											  "ransac_mahalanobisDistanceThreshold",
											  "normalizationStd",
											  "ransac_fuseMaxDiffXY",
											  "ransac_fuseMaxDiffPhi_DEG",
											  "kernel_rho",
											  "Axy_aprox_derivatives",
											  "LM_initial_lambda",
											  "corresponding_points_decimation"};
const std::vector<std::string> kIcpBool = {"onlyUniqueRobust",	 "doRANSAC",			 "ransac_fuseByCorrsMatch",
										   "use_kernel",		 "skip_cov_calculation", "skip_quality_calculation"};
// CMetricMapBuilderICP::TConfigParams keys (map definitions come on top: *_count, likelihoodMapSelection).
const std::vector<std::string> kSlamNumeric = {"insertionLinDistance", "insertionAngDistance", "localizationLinDistance",
											   "localizationAngDistance", "minICPgoodnessToAccept"};

void checkTypes(const mrpt::config::CConfigFileBase& cfg, const std::string& s, const std::vector<std::string>& numeric,
				const std::vector<std::string>& flags)
{
	for (const auto& k : numeric)
	{
		double v = 0;
		loadValue(cfg, s, k, v);
	}
	for (const auto& k : flags)
	{
		bool v = false;
		loadValue(cfg, s, k, v);
	}
}

void checkEnum(const mrpt::config::CConfigFileBase& cfg, const std::string& s, const std::string& key, const std::vector<std::string>& allowed)
{
	std::string v;
	loadValue(cfg, s, key, v);
	if (!v.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end())
		throwConfigError(s, key, "unknown value '" + v + "'");
}

double valueOr(const mrpt::config::CConfigFileBase& cfg, const std::string& s, const std::string& k, double def)
{
	loadValue(cfg, s, k, def);
	return def;
}

void validateIcpSection(const mrpt::config::CConfigFileBase& cfg, const std::string& s)
{
	std::vector<std::string> known = kIcpNumeric;
	known.insert(known.end(), kIcpBool.begin(), kIcpBool.end());
	known.push_back("ICP_algorithm");
	known.push_back("ICP_covariance_method");
	requireKnownKeys(cfg, s, known);
	checkTypes(cfg, s, kIcpNumeric, kIcpBool);
	checkEnum(cfg, s, "ICP_algorithm", {"icpClassic", "icpLevenbergMarquardt"});
	checkEnum(cfg, s, "ICP_covariance_method", {"icpCovLinealMSE", "icpCovFiniteDifferences"});
	requireInRange(s, "maxIterations", valueOr(cfg, s, "maxIterations", 40), 1, 100000);
	requirePositive(s, "thresholdDist", valueOr(cfg, s, "thresholdDist", 0.75));
	requireInRange(s, "thresholdAng_DEG", valueOr(cfg, s, "thresholdAng_DEG", 0.15), 0, 180);
	requireInRange(s, "ALFA", valueOr(cfg, s, "ALFA", 0.5), 0, 0.999);
	requirePositive(s, "smallestThresholdDist", valueOr(cfg, s, "smallestThresholdDist", 0.1));
	requireInRange(s, "corresponding_points_decimation", valueOr(cfg, s, "corresponding_points_decimation", 5), 1, 1000);
}

void validateSlamSection(const mrpt::config::CConfigFileBase& cfg, const std::string& s)
{
	std::vector<std::string> keys;
	cfg.getAllKeys(s, keys);
	for (const auto& k : keys)
	{
		const bool mapKey = (k.size() > 6 && k.compare(k.size() - 6, 6, "_count") == 0) || k == "likelihoodMapSelection" ||
							k.rfind("enableInsertion", 0) == 0;
		const bool own = std::find(kSlamNumeric.begin(), kSlamNumeric.end(), k) != kSlamNumeric.end() ||
						 k == "matchAgainstTheGrid" || k == "verbosity_level";
		if (!mapKey && !own) throwConfigError(s, k, "unknown key");
		if (mapKey && k != "likelihoodMapSelection" && k.rfind("enableInsertion", 0) != 0)
			requireInRange(s, k, valueOr(cfg, s, k, 0), 0, 100);
	}
	checkTypes(cfg, s, kSlamNumeric, {"matchAgainstTheGrid"});
	requireInRange(s, "insertionLinDistance", valueOr(cfg, s, "insertionLinDistance", 1.0), 0, 1000);
	requireInRange(s, "insertionAngDistance", valueOr(cfg, s, "insertionAngDistance", 30), 0, 360);
	requireInRange(s, "localizationLinDistance", valueOr(cfg, s, "localizationLinDistance", 0.2), 0, 1000);
	requireInRange(s, "localizationAngDistance", valueOr(cfg, s, "localizationAngDistance", 30), 0, 360);
	requireInRange(s, "minICPgoodnessToAccept", valueOr(cfg, s, "minICPgoodnessToAccept", 0.4), 0, 1);
}

void copySection(const mrpt::config::CConfigFileBase& from, const std::string& s, mrpt::config::CConfigFileMemory& to)
{
	std::vector<std::string> keys;
	from.getAllKeys(s, keys);
	for (const auto& k : keys) to.write(s, k, from.read_string(s, k, "", false));
}

/** True if the section defines maps at all (any "<map>_count" key, even = 0). */
bool definesMaps(const mrpt::config::CConfigFileBase& cfg, const std::string& s)
{
	std::vector<std::string> keys;
	cfg.getAllKeys(s, keys);
	for (const auto& k : keys)
		if (k.size() > 6 && k.compare(k.size() - 6, 6, "_count") == 0) return true;
	return false;
}

void addDefaultPointsMap(mrpt::maps::TSetOfMetricMapInitializers& maps)
{
	mrpt::maps::CSimplePointsMap::TMapDefinition def;
	def.insertionOpts.minDistBetweenLaserPoints = 0.05f;
	def.insertionOpts.isPlanarMap = true;
	maps.push_back(def);
}

bool hasMapOfClass(const mrpt::maps::TSetOfMetricMapInitializers& maps, const mrpt::rtti::TRuntimeClassId* cls)
{
	for (const auto& m : maps)
	{
		const mrpt::rtti::TRuntimeClassId* c = m->getMetricMapClassType().get();
		if (c && c->derivedFrom(cls)) return true;
	}
	return false;
}

/** Loads the builder options from the stored text into `opts` and `icp`. */
void loadStored(const PoseEstimator::Parameters& p, mrpt::slam::CMetricMapBuilderICP::TConfigParams& opts, mrpt::slam::CICP::TConfigParams& icp)
{
	const mrpt::config::CConfigFileMemory mem(p.icp_sections);
	opts.loadFromConfigFile(mem, p.icp_slam_section);
	icp.loadFromConfigFile(mem, p.icp_section);
	if (!definesMaps(mem, p.icp_slam_section)) addDefaultPointsMap(opts.mapInitializers);
	const bool wantGrid = opts.matchAgainstTheGrid;
	if (wantGrid && !hasMapOfClass(opts.mapInitializers, CLASS_ID(mrpt::maps::COccupancyGridMap2D)))
		throwConfigError(p.icp_slam_section, "occupancyGrid_count", "matchAgainstTheGrid = true needs an occupancy grid map");
	if (!wantGrid && !hasMapOfClass(opts.mapInitializers, CLASS_ID(mrpt::maps::CPointsMap)))
		throwConfigError(p.icp_slam_section, "pointsMap_count", "ICP-SLAM needs a points map to match scans against");
}
}  // namespace

std::string validateAndCopyIcpSections(const mrpt::config::CConfigFileBase& cfg, const std::string& slam_section, const std::string& icp_section)
{
	validateSlamSection(cfg, slam_section);
	validateIcpSection(cfg, icp_section);
	mrpt::config::CConfigFileMemory mem;
	std::vector<std::string> sections;
	cfg.getAllSections(sections);
	for (const auto& s : sections)
		if (s == icp_section || s == slam_section || s.rfind(slam_section + "_", 0) == 0) copySection(cfg, s, mem);
	return mem.getContent();
}

void writeIcpSections(const PoseEstimator::Parameters& p, mrpt::config::CConfigFileBase& c, const std::string& section)
{
	const mrpt::config::CConfigFileMemory mem(p.icp_sections);
	std::vector<std::string> sections, keys;
	mem.getAllSections(sections);
	for (const auto& s : sections)
	{
		std::string name = s;
		if (s == p.icp_section) name = section + "_icp_ICP";
		else if (s.rfind(p.icp_slam_section, 0) == 0) name = section + "_icp_MappingApplication" + s.substr(p.icp_slam_section.size());
		mem.getAllKeys(s, keys);
		for (const auto& k : keys) c.write(name, k, mem.read_string(s, k, "", false));
	}
}

IcpConfig makeIcpConfig(const PoseEstimator::Parameters& p)
{
	mrpt::system::VerbosityLevel level = mrpt::system::LVL_INFO;
	mrpt::slam::CMetricMapBuilderICP::TConfigParams opts(level);
	IcpConfig c;
	loadStored(p, opts, c.icp);
	c.matchAgainstTheGrid = opts.matchAgainstTheGrid;
	c.insertionLinDistance = opts.insertionLinDistance;
	c.insertionAngDistance = opts.insertionAngDistance;
	c.localizationLinDistance = opts.localizationLinDistance;
	c.localizationAngDistance = opts.localizationAngDistance;
	c.minICPgoodnessToAccept = opts.minICPgoodnessToAccept;
	c.maps = opts.mapInitializers;
	return c;
}

void configureStockBuilder(const PoseEstimator::Parameters& p, mrpt::slam::CMetricMapBuilderICP& builder)
{
	const auto keep = builder.getMinLoggingLevel();
	loadStored(p, builder.ICP_options, builder.ICP_params);
	builder.setMinLoggingLevel(keep);  // the section's verbosity_level would override ours
}
}  // namespace lsm::pose::detail

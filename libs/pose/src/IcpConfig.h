#pragma once
/** @file IcpConfig.h (private)
 * The ICP sections of PoseEstimator::Parameters turned into MRPT's own option structs, with the
 * validation MRPT's loaders skip (they read "abc" as 0 and ignore unknown keys).
 */
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/maps/TMetricMapInitializer.h>
#include <mrpt/slam/CICP.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

#include <string>

#include "lsm/pose/PoseEstimator.h"

namespace lsm::pose::detail
{
/** What our ICP-SLAM loop uses of CMetricMapBuilderICP::TConfigParams, plus CICP's options. */
struct IcpConfig
{
	bool matchAgainstTheGrid = false;
	double insertionLinDistance = 1.0;	//!< [m]
	double insertionAngDistance = 0.5;	//!< [rad]
	double localizationLinDistance = 0.2;  //!< [m]
	double localizationAngDistance = 0.5;  //!< [rad]
	double minICPgoodnessToAccept = 0.4;
	mrpt::maps::TSetOfMetricMapInitializers maps;
	mrpt::slam::CICP::TConfigParams icp;
};

/** Validates the ICP sections of `cfg` (section names as given) and returns their text (the
 * MappingApplication section, its map sub-sections and the ICP section). Throws ConfigError. */
std::string validateAndCopyIcpSections(const mrpt::config::CConfigFileBase& cfg, const std::string& slam_section, const std::string& icp_section);

/** Writes Parameters::icp_sections into `c` as [<section>_icp_MappingApplication*] and [<section>_icp_ICP]. */
void writeIcpSections(const PoseEstimator::Parameters& p, mrpt::config::CConfigFileBase& c, const std::string& section);

/** Builds the options from Parameters::icp_sections (MRPT defaults where empty; one
 * CSimplePointsMap when no map is defined). */
IcpConfig makeIcpConfig(const PoseEstimator::Parameters& p);

/** Applies the same sections to a stock builder (before its initialize()). */
void configureStockBuilder(const PoseEstimator::Parameters& p, mrpt::slam::CMetricMapBuilderICP& builder);

}  // namespace lsm::pose::detail

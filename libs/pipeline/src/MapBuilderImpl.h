#pragma once
// Private: the algorithm objects a MapBuilder owns.
#include <mrpt/maps/CMultiMetricMap.h>

#include <memory>
#include <string>

#include "lsm/pipeline/MapBuilder.h"
#include "lsm/safety/SafetyAnalyzer.h"
#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/DisparityToPoints.h"
#include "lsm/stereo/StereoRectifier.h"

namespace lsm::pipeline
{
struct MapBuilder::Impl
{
	mrpt::maps::CMultiMetricMap maps;  //!< holds the voxel map and the safety grid ([MetricMaps])
	stereo::StereoRectifier rectifier;
	std::unique_ptr<stereo::DisparityAlgorithm> disparity;
	std::unique_ptr<stereo::DisparityToPoints> to_points;
	safety::SafetyAnalyzer analyzer;
};

}  // namespace lsm::pipeline

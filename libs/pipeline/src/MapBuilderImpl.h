#pragma once
// Private: the algorithm objects a MapBuilder owns.
#include <mrpt/maps/CMultiMetricMap.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lsm/pipeline/MapBuilder.h"
#include "lsm/motion/MotionDropOffDetector.h"
#include "lsm/safety/ProjectionRules.h"
#include "lsm/safety/ReachMemory.h"
#include "lsm/safety/SafetyAnalyzer.h"
#include "lsm/stereo/DisparityAlgorithm.h"
#include "lsm/stereo/DisparityToPoints.h"
#include "lsm/stereo/GroundCalibration.h"
#include "lsm/stereo/SegmentationStereo.h"
#include "lsm/stereo/StereoRectifier.h"

namespace lsm::pipeline
{
/** What the background job of a stereo frame prepares (MapBuilder::prepareFrame). */
struct MapBuilder::Prepared
{
	stereo::RectifiedStereoPair pair;
	cv::Mat disparity;	//!< empty for md alone
	cv::Mat kinds;	//!< ss: the plane kind mask of this frame
	stereo::SegmentationStereo::StepTimes ss_times;
	double image_ms = 0, rectify_ms = 0, disparity_ms = 0;
	double max_disparity_px = 0;  //!< the search of this frame's disparity (after setRig)
};

struct MapBuilder::Impl
{
	mrpt::maps::CMultiMetricMap maps;  //!< holds the voxel map and the safety grid ([MetricMaps])
	/** One background stereo job: rectification and disparity of one frame at a time. */
	struct StereoWorker
	{
		stereo::StereoRectifier rectifier;
		std::unique_ptr<stereo::DisparityAlgorithm> disparity;
		const stereo::SegmentationStereo* ss = nullptr;	 //!< `disparity` when the method is ss (for the plane kinds)
	};
	std::vector<StereoWorker> workers;	//!< [build] stereo_jobs of them
	std::unique_ptr<stereo::DisparityToPoints> to_points;
	safety::SafetyAnalyzer analyzer;  //!< cs: the 2009 analysis
	safety::ReachMemory reach_memory;	 //!< the analysis' reachability verdicts over the run (prior_seed_fraction)
	safety::ProjectionRules projection;	 //!< ss: the 2008 §VI rules
	std::unique_ptr<motion::MotionDropOffDetector> md;	//!< md, cs+md, ss+md
	std::vector<uint8_t> kinds;	 //!< ss: plane kind per 3D point (scratch)
	/** [camera_calibration] (mode report / correct): the first frames are held, measured with
	 * their own rectifier and correlation matcher, and released once the verdict is known. */
	struct Calibration
	{
		stereo::GroundCalibration calibration;
		stereo::StereoRectifier rectifier;
		std::unique_ptr<stereo::DisparityAlgorithm> matcher;
		std::vector<stereo::GroundFrameFit> fits;
		std::vector<std::pair<std::shared_ptr<mrpt::obs::CObservationStereoImages>, int>> held;	 //!< observation, frame index
		std::optional<stereo::GroundCalibrationResult> result;
	};
	std::unique_ptr<Calibration> calib;	 //!< null when mode = off
};

}  // namespace lsm::pipeline

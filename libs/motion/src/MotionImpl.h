#pragma once
/** @file MotionImpl.h  Internal data and steps of MotionDropOffDetector (Algorithm 1). */
#include <mrpt/math/TPoint2D.h>
#include <mrpt/poses/CPose3D.h>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/ximgproc/fast_line_detector.hpp>
#include <vector>

#include "lsm/motion/GroundProjection.h"
#include "lsm/motion/MotionDropOffDetector.h"

namespace lsm::motion
{
using Params = MotionDropOffDetector::Parameters;

/** A line segment of one image with its ground projection. */
struct Segment
{
	cv::Point2f a, b;  //!< endpoints, a.x <= b.x [px]
	cv::Point2f dir;  //!< unit a -> b
	cv::Point2f n;	//!< unit normal pointing up in the image (n.y <= 0)
	float length = 0;
	mrpt::math::TPoint2D ground_a, ground_b;  //!< map frame, z = 0 [m]

	Segment(const cv::Point2f& p, const cv::Point2f& q);
	/** Signed distance of p from the segment's line, positive above [px]. */
	float perp(const cv::Point2f& p) const { return (p - a).dot(n); }
	/** Position of p's foot along the line from a [px]. */
	float along(const cv::Point2f& p) const { return (p - a).dot(dir); }
	cv::Point2f at(float s) const { return a + s * dir; }
};

/** One frame of the history: everything computed once and reused while it is I1 or I2. */
struct FrameData
{
	int index = 0;
	cv::Mat grey;  //!< the image as given, grey
	cv::Mat smooth;	 //!< grey after the blur of step 1 (lines, GFTT, tracking, strips)
	GroundCamera cam;
	mrpt::poses::CPose3D T_map_robot;
	std::vector<Segment> segments;	//!< after step 2
	std::vector<cv::KeyPoint> keypoints;  //!< features in the bands of `segments`
	cv::Mat descriptors;  //!< ORB descriptors (feature_type = orb)
};

/** A matched edge pair (step 3): segment i1 of I1, i2 of I2, the overlap [s0, s1] along i1. */
struct EdgeMatch
{
	int i1 = 0, i2 = 0;
	float s0 = 0, s1 = 0;
	double ncc = 0;
};

/** Step 1: line segments of the smoothed grey image (FastLineDetector). */
std::vector<Segment> detectSegments(const cv::Mat& smooth, cv::ximgproc::FastLineDetector& fld);
/** Step 2: keeps segments of slope <= max and both ends on the ground within range; sets ground_*. */
void filterSegments(std::vector<Segment>& segs, const GroundCamera& cam, const mrpt::poses::CPose3D& T_map_robot, const Params& p);
/** Steps 4-5 for one frame: features inside the bands around its segments (ORB keypoints and
 * descriptors when `orb` is given, else Shi-Tomasi corners). */
void computeBandFeatures(FrameData& f, cv::ORB* orb, const Params& p);
/** Step 3: matches of f1's segments in f2 (H12 = ground homography I1 -> I2). */
std::vector<EdgeMatch> matchEdges(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const Params& p);
/** Steps 6-13 for every match: feature matching per side, modes, deltas, decision; also the
 * frame's ground offset (median residual of all tracked features; dense: of the below sides). */
std::vector<EdgeObservation> measureEdges(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const std::vector<EdgeMatch>& m,
										  const Params& p, double& ground_offset_px);

/** Steps 6-13 with feature_type = dense: each side's band aligned as a whole (MotionDense.cpp). */
std::vector<EdgeObservation> measureEdgesDense(const FrameData& f1, const FrameData& f2, const cv::Matx33d& H12, const std::vector<EdgeMatch>& m,
											   const Params& p, double& ground_offset_px);
/** An observation of the matched pair with its images, ground segment, ground parallax (H12 and
 * H_inf = infiniteHomography of the pair, computed once per pair) and NCC, not yet measured. */
EdgeObservation edgeObservation(const Segment& e1, const Segment& e2, const EdgeMatch& m, const cv::Matx33d& H12, const cv::Matx33d& H_inf);
/** Steps 9-13 from the two sides' deltas (da above, db below, as residuals; see the file doc of
 * MotionDropOffDetector.h): signs, delta_ab, the below-is-ground check, the decision. */
void decideEdge(EdgeObservation& o, double da, double db, const FrameData& f1, const FrameData& f2, const Segment& e1, double ground_offset_px, const Params& p);

/** Bilinear sample of an 8-bit grey image (clamped at the border). */
float sampleBilinear(const cv::Mat& grey, float x, float y);

}  // namespace lsm::motion

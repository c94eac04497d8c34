#include "lsm/sim/DisparityTruth.h"

#include <mrpt/poses/CPose3DQuat.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>  // IMWRITE_PNG_COMPRESSION
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/ImageFiles.h"

namespace fs = std::filesystem;

namespace lsm::sim
{
DisparityTruth disparityTruth(const cv::Mat& depth_left, const cv::Mat& depth_right, double f_px, double baseline_m, double occlusion_tol_px, double jump_px,
							  int disc_radius_px)
{
	CV_Assert(depth_left.type() == CV_32FC1 && depth_right.type() == CV_32FC1 && depth_left.size() == depth_right.size());
	const int H = depth_left.rows, W = depth_left.cols;
	const double fb = f_px * baseline_m;
	DisparityTruth t;
	t.disparity_px.create(H, W, CV_32FC1);
	t.nonocc = cv::Mat::zeros(H, W, CV_8UC1);
	for (int r = 0; r < H; ++r)
	{
		const float* zl = depth_left.ptr<float>(r);
		const float* zr = depth_right.ptr<float>(r);
		float* d = t.disparity_px.ptr<float>(r);
		uint8_t* m = t.nonocc.ptr<uint8_t>(r);
		for (int c = 0; c < W; ++c)
		{
			d[c] = zl[c] > 0 ? static_cast<float>(fb / zl[c]) : 0.0f;
			if (!(d[c] > 0)) continue;
			const double xr = c - d[c];
			if (xr < 0 || xr > W - 1) continue;	 // outside the right image
			const int x0 = static_cast<int>(std::floor(xr));
			for (int x : {x0, x0 + 1})
				if (x >= 0 && x < W && zr[x] > 0 && std::abs(fb / zr[x] - d[c]) <= occlusion_tol_px) m[c] = 255;
		}
	}
	cv::Mat jump = cv::Mat::zeros(H, W, CV_8UC1);
	auto differs = [&](float a, float b) { return (a > 0) != (b > 0) || (a > 0 && std::abs(a - b) > jump_px); };
	for (int r = 0; r < H; ++r)
		for (int c = 0; c < W; ++c)
		{
			const float a = t.disparity_px.at<float>(r, c);
			if (c + 1 < W && differs(a, t.disparity_px.at<float>(r, c + 1))) jump.at<uint8_t>(r, c) = jump.at<uint8_t>(r, c + 1) = 255;
			if (r + 1 < H && differs(a, t.disparity_px.at<float>(r + 1, c))) jump.at<uint8_t>(r, c) = jump.at<uint8_t>(r + 1, c) = 255;
		}
	const int k = 2 * std::max(0, disc_radius_px) + 1;
	cv::dilate(jump, t.disc, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
	t.disc &= t.nonocc;
	return t;
}

void writeMiddleburyScene(const std::string& dir, const cv::Mat& left_bgr, const cv::Mat& right_bgr, const DisparityTruth& truth)
{
	fs::create_directories(dir);
	const cv::Mat& d = truth.disparity_px;
	cv::Mat gt16(d.size(), CV_16UC1);
	double max_d = 0;
	for (int r = 0; r < d.rows; ++r)
		for (int c = 0; c < d.cols; ++c)
		{
			const float v = d.at<float>(r, c);
			const bool fits = v > 0 && v < 255.99f;	 // d >= 256 px does not fit 16 bits: unknown
			gt16.at<uint16_t>(r, c) = fits ? static_cast<uint16_t>(std::lround(v * 256.0)) : 0;
			if (fits) max_d = std::max(max_d, static_cast<double>(v));
		}
	const cv::Mat all = gt16 > 0;
	const std::vector<int> fast = {cv::IMWRITE_PNG_COMPRESSION, 1};
	writeImageAtomically(dir + "/imL.png", left_bgr, fast);
	writeImageAtomically(dir + "/imR.png", right_bgr, fast);
	writeImageAtomically(dir + "/groundtruth.png", gt16, fast);
	writeImageAtomically(dir + "/all.png", all, fast);
	writeImageAtomically(dir + "/nonocc.png", truth.nonocc & all, fast);
	writeImageAtomically(dir + "/disc.png", truth.disc & all, fast);
	writeTextFileAtomically(dir + "/info.txt", "256\n" + std::to_string(std::max(1, static_cast<int>(std::ceil(max_d)))) + "\n");
}

void writeRigFile(const std::string& path, double fx, double fy, double cx, double cy, double baseline_m, const mrpt::poses::CPose3D& T_robot_cam)
{
	const mrpt::poses::CPose3DQuat q(T_robot_cam);
	std::ostringstream os;
	os << std::setprecision(10) << "# lsm-sim: the rectified pair's rig; fx fy cx cy baseline_m, then the left camera on the robot: x y z qw qx qy qz\n"
	   << fx << ' ' << fy << ' ' << cx << ' ' << cy << ' ' << baseline_m << '\n'
	   << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.quat().r() << ' ' << q.quat().x() << ' ' << q.quat().y() << ' ' << q.quat().z() << '\n';
	writeTextFileAtomically(path, os.str());
}
}  // namespace lsm::sim

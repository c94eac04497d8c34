#include "lsm/importer/ImportApp.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservationStereoImages.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <ostream>
#include <set>
#include <stdexcept>

#include "lsm/core/FileUtils.h"
#include "lsm/core/Params.h"
#include "lsm/core/RawlogWriter.h"
#include "lsm/core/Trajectory.h"
#include "lsm/importer/PoseFiles.h"
#include "lsm/importer/StereoCalibrationFiles.h"

namespace fs = std::filesystem;

namespace lsm::importer
{
void ImportParameters::loadFromConfigFile(const mrpt::config::CConfigFileBase& cfg, const std::string& section)
{
	requireKnownKeys(cfg, section,
					 {"sensor_label", "calib_format", "kitti_left_cam", "fps", "start_time", "camera_x_m", "camera_y_m", "camera_z_m", "camera_yaw_deg",
					  "camera_pitch_down_deg", "camera_roll_deg", "poses_format"});
	LSM_LOAD_PARAM(sensor_label);
	LSM_LOAD_PARAM(calib_format);
	LSM_LOAD_PARAM(kitti_left_cam);
	LSM_LOAD_PARAM(fps);
	LSM_LOAD_PARAM(start_time);
	LSM_LOAD_PARAM(camera_x_m);
	LSM_LOAD_PARAM(camera_y_m);
	LSM_LOAD_PARAM(camera_z_m);
	LSM_LOAD_PARAM(camera_yaw_deg);
	LSM_LOAD_PARAM(camera_pitch_down_deg);
	LSM_LOAD_PARAM(camera_roll_deg);
	LSM_LOAD_PARAM(poses_format);
	if (sensor_label.empty()) throwConfigError(section, "sensor_label", "must not be empty");
	for (const auto& [key, val, allowed] : {std::tuple{"calib_format", calib_format, std::set<std::string>{"auto", "kitti", "middlebury", "ros"}},
											std::tuple{"poses_format", poses_format, std::set<std::string>{"auto", "tum", "kitti"}}})
		if (!allowed.count(val)) throwConfigError(section, key, "unknown value '" + val + "'");
	if (kitti_left_cam != 0 && kitti_left_cam != 2) throwConfigError(section, "kitti_left_cam", "must be 0 or 2");
	requireInRange(section, "fps", fps, 1e-3, 1e4);
	requireInRange(section, "start_time", start_time, 1, 1e11);
	for (const auto& [key, v] : {std::pair{"camera_x_m", camera_x_m}, {"camera_y_m", camera_y_m}, {"camera_z_m", camera_z_m}})
		requireInRange(section, key, v, -100, 100);
	for (const auto& [key, v] : {std::pair{"camera_yaw_deg", camera_yaw_deg}, {"camera_pitch_down_deg", camera_pitch_down_deg}, {"camera_roll_deg", camera_roll_deg}})
		requireInRange(section, key, v, -180, 180);
}

void ImportParameters::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	MRPT_SAVE_CONFIG_VAR_COMMENT(sensor_label, "sensorLabel of the observations");
	MRPT_SAVE_CONFIG_VAR_COMMENT(calib_format, "auto | kitti | middlebury | ros");
	MRPT_SAVE_CONFIG_VAR_COMMENT(kitti_left_cam, "KITTI left camera: 0 or 2");
	MRPT_SAVE_CONFIG_VAR_COMMENT(fps, "frame rate without a timestamps file [Hz]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(start_time, "UNIX time added to relative times [s]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_x_m, "left camera x on the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_y_m, "left camera y on the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_z_m, "left camera height on the robot [m]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_yaw_deg, "camera yaw on the robot [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_pitch_down_deg, "camera downward pitch [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(camera_roll_deg, "camera roll about its optical axis [deg]");
	MRPT_SAVE_CONFIG_VAR_COMMENT(poses_format, "auto | tum | kitti");
}

namespace
{
bool isImageFile(const fs::path& p)
{
	return fs::is_regular_file(p) && hasImageExtension(p);
}

std::vector<fs::path> listImages(const std::string& dir)
{
	std::vector<fs::path> v;
	for (const auto& e : fs::directory_iterator(dir))
		if (isImageFile(e.path())) v.push_back(e.path());
	std::sort(v.begin(), v.end());
	if (v.empty()) throw std::runtime_error("image folder '" + dir + "' holds no images (.png, .jpg, .ppm, .pgm, .bmp, .tif)");
	return v;
}

double absoluteTime(double t, double start_time) { return t < 1e8 ? start_time + t : t; }

/** T_map_robot of every frame from the pose file (TUM: as is; KITTI: camera-0 poses turned into
 * robot poses with the camera's mounting, the map frame = the robot at the first pose). */
TimedPoses readPoses(const std::string& path, std::string format, const std::vector<double>& times, const mrpt::poses::CPose3D& T_robot_cam,
					 double start_time)
{
	if (format == "auto") format = detectPoseFormat(path);
	TimedPoses out;
	if (format == "tum")
	{
		for (auto p : readTum(path))
		{
			p.t = absoluteTime(p.t, start_time);
			out.push_back(p);
		}
		return out;
	}
	const auto cams = readKittiPoses(path);
	if (cams.size() != times.size())
		throw std::runtime_error("pose file '" + path + "' has " + std::to_string(cams.size()) + " poses for " + std::to_string(times.size()) +
								 " image pairs");
	const mrpt::poses::CPose3D T_cam_robot = -T_robot_cam;
	for (size_t i = 0; i < cams.size(); ++i) out.push_back({times[i], T_robot_cam + cams[i] + T_cam_robot});
	return out;
}
}  // namespace

std::vector<ImagePair> findImagePairs(const std::string& left, const std::string& right)
{
	for (const auto& p : {left, right})
		if (!fs::exists(p)) throw std::runtime_error("image path '" + p + "' does not exist");
	if (fs::is_regular_file(left) != fs::is_regular_file(right))
		throw std::runtime_error("--left '" + left + "' and --right '" + right + "' must both be folders or both be image files");
	if (fs::is_regular_file(left)) return {{left, right}};
	const auto L = listImages(left), R = listImages(right);
	std::set<std::string> rnames;
	for (const auto& r : R) rnames.insert(r.filename().string());
	size_t common = 0;
	for (const auto& l : L) common += rnames.count(l.filename().string());
	std::vector<ImagePair> pairs;
	if (common == 0)  // different naming (imL_0001 / imR_0001): pair by order
	{
		if (L.size() != R.size())
			throw std::runtime_error("left folder '" + left + "' has " + std::to_string(L.size()) + " images, right folder '" + right + "' has " +
									 std::to_string(R.size()) + " (no common file names, so pairs are matched by order)");
		for (size_t i = 0; i < L.size(); ++i) pairs.push_back({L[i].string(), R[i].string()});
		return pairs;
	}
	std::set<std::string> used;
	for (const auto& l : L)
	{
		const fs::path r = fs::path(right) / l.filename();
		if (!rnames.count(l.filename().string())) throw std::runtime_error("left image '" + l.string() + "' has no right image '" + r.string() + "'");
		pairs.push_back({l.string(), r.string()});
		used.insert(l.filename().string());
	}
	for (const auto& r : R)
		if (!used.count(r.filename().string()))
			throw std::runtime_error("right image '" + r.string() + "' has no left image '" + (fs::path(left) / r.filename()).string() + "'");
	return pairs;
}

namespace
{
/** Image size of `path` (decoded, so unreadable files are found before anything is written). */
cv::Size imageSize(const std::string& path)
{
	const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
	if (m.empty()) throw std::runtime_error("image '" + path + "' cannot be read");
	return m.size();
}

mrpt::img::TStereoCamera loadCalibration(const ImportOptions& opt, const ImportParameters& p, cv::Size size)
{
	const std::string fmt = p.calib_format == "auto" ? detectCalibrationFormat(opt.calib) : p.calib_format;
	if (fmt == "ros" && opt.calib_right.empty()) throw std::runtime_error("calibration '" + opt.calib + "' is a camera_info file: give the right camera's with --calib-right");
	if (fmt == "kitti") return readKittiCalibration(opt.calib, p.kitti_left_cam, size.width, size.height);
	if (fmt == "middlebury") return readMiddleburyCalibration(opt.calib);
	return readCameraInfoPair(opt.calib, opt.calib_right);
}

mrpt::config::CConfigFileMemory loadConfig(const ImportOptions& opt)
{
	mrpt::config::CConfigFileMemory cfg;
	if (!opt.config.empty())
	{
		if (!fs::exists(opt.config)) throw std::runtime_error("config file '" + opt.config + "' does not exist");
		cfg.setContent(readIniText(opt.config));
	}
	for (const auto& [k, v] : opt.overrides) cfg.write("import", k, v);
	return mrpt::config::CConfigFileMemory(cfg.getContent());  // re-parse: trims MRPT's padded keys
}
}  // namespace

int runImportApp(const ImportOptions& opt, std::ostream& out)
{
	const auto t0 = std::chrono::steady_clock::now();
	ImportParameters p;
	p.loadFromConfigFile(loadConfig(opt), "import");
	if (opt.out.empty() || fs::path(opt.out).extension() != ".rawlog") throw std::runtime_error("--out '" + opt.out + "': expected a file name ending in .rawlog");
	const auto pairs = findImagePairs(opt.left, opt.right);
	// Check every input before writing anything.
	const cv::Size size = imageSize(pairs.front().left);
	const auto cal = loadCalibration(opt, p, size);
	for (const auto& pr : pairs)
		for (const auto& f : {pr.left, pr.right})
		{
			const cv::Size s = imageSize(f);
			if (s != size)
				throw std::runtime_error("image '" + f + "' is " + std::to_string(s.width) + "x" + std::to_string(s.height) + ", the first left image '" +
										 pairs.front().left + "' is " + std::to_string(size.width) + "x" + std::to_string(size.height));
		}
	if (static_cast<int>(cal.leftCamera.ncols) != size.width || static_cast<int>(cal.leftCamera.nrows) != size.height)
		throw std::runtime_error("calibration '" + opt.calib + "' is for " + std::to_string(cal.leftCamera.ncols) + "x" + std::to_string(cal.leftCamera.nrows) +
								 " images, image '" + pairs.front().left + "' is " + std::to_string(size.width) + "x" + std::to_string(size.height));
	std::vector<double> times;
	if (!opt.times.empty())
	{
		times = readTimesFile(opt.times);
		if (times.size() != pairs.size())
			throw std::runtime_error("timestamps file '" + opt.times + "' has " + std::to_string(times.size()) + " times for " + std::to_string(pairs.size()) +
									 " image pairs");
		for (double& t : times) t = absoluteTime(t, p.start_time);
	}
	else
		for (size_t i = 0; i < pairs.size(); ++i) times.push_back(p.start_time + i / p.fps);
	const auto T_robot_cam = cameraPoseOnRobot(p.camera_x_m, p.camera_y_m, p.camera_z_m, p.camera_yaw_deg * M_PI / 180, p.camera_pitch_down_deg * M_PI / 180,
											   p.camera_roll_deg * M_PI / 180);
	TimedPoses poses;
	if (!opt.poses.empty()) poses = readPoses(opt.poses, p.poses_format, times, T_robot_cam, p.start_time);

	out << "lsm-import: " << pairs.size() << " stereo pairs " << size.width << "x" << size.height << " from " << opt.left << " + " << opt.right
		<< "; calibration " << opt.calib << (opt.calib_right.empty() ? "" : " + " + opt.calib_right) << ": fx " << cal.leftCamera.fx() << " px, baseline "
		<< baselineOf(cal) << " m, right cx - left cx " << cal.rightCamera.cx() - cal.leftCamera.cx() << " px" << std::endl;
	RawlogWriter writer(opt.out);
	for (size_t i = 0; i < pairs.size(); ++i)
	{
		auto obs = mrpt::obs::CObservationStereoImages::Create();
		obs->sensorLabel = p.sensor_label;
		obs->timestamp = mrpt::Clock::fromDouble(times[i]);
		obs->leftCamera = cal.leftCamera;
		obs->rightCamera = cal.rightCamera;
		obs->rightCameraPose = mrpt::poses::CPose3DQuat(cal.rightCameraPose);
		obs->cameraPose = mrpt::poses::CPose3DQuat(T_robot_cam);
		obs->hasImageRight = true;
		char base[96];
		std::snprintf(base, sizeof(base), "%s_%06zu", p.sensor_label.c_str(), i);
		for (const auto& [src, side, img] : {std::tuple{pairs[i].left, "_left", &obs->imageLeft}, std::tuple{pairs[i].right, "_right", &obs->imageRight}})
		{
			const std::string name = std::string(base) + side + fs::path(src).extension().string();
			fs::copy_file(src, fs::path(writer.imagesDir()) / name, fs::copy_options::overwrite_existing);
			img->setExternalStorage(name);
		}
		writer.write(*obs);
		if (!opt.quiet && ((i + 1) % 100 == 0 || i + 1 == pairs.size()))
		{
			const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
			out << "  pair " << i + 1 << "/" << pairs.size() << "  " << std::fixed << std::setprecision(1) << (i + 1) / std::max(el, 1e-9) << " pairs/s  ETA "
				<< std::setprecision(0) << (pairs.size() - i - 1) * el / (i + 1) << " s" << std::defaultfloat << std::endl;
		}
	}
	writer.close();
	out << "lsm-import: wrote " << opt.out << " (" << pairs.size() << " CObservationStereoImages, images in " << writer.imagesDir() << ")\n";
	if (writer.staleImagesRemoved() > 0)
		out << "lsm-import: removed " << writer.staleImagesRemoved() << " images of an earlier rawlog from " << writer.imagesDir() << "\n";
	const std::string tum = (fs::path(opt.out).parent_path() / (fs::path(opt.out).stem().string() + ".tum")).string();
	if (poses.empty() && fs::exists(tum))
	{
		// An earlier import's trajectory beside the new rawlog would be taken for its poses: kept
		// under another name, in case it was not an earlier import's.
		fs::rename(tum, tum + ".old");
		out << "lsm-import: renamed " << tum << " to " << tum << ".old (poses of an earlier import; this one has no --poses)\n";
	}
	if (!poses.empty())
	{
		writeTum(tum, poses);
		out << "lsm-import: wrote " << tum << " (" << poses.size() << " poses T_map_robot; lsm-build: [pose] mode = file, trajectory_file = " << tum << ")\n";
	}
	return 0;
}

}  // namespace lsm::importer

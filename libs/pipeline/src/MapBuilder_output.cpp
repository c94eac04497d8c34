// MapBuilder: the output files of DESIGN §2 (report.json is composed by BuildApp).
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>

#include "MapBuilderImpl.h"
#include "lsm/core/FileUtils.h"
#include "lsm/maps/CLogOddsVoxelMap.h"
#include "lsm/maps/CMotionDropOffGrid.h"
#include "lsm/safety/MotionFusion.h"
#include "lsm/maps/CSafetyGridMap.h"
#include "lsm/pipeline/MapBuilder.h"

namespace fs = std::filesystem;

namespace lsm::pipeline
{
namespace
{
void writeScene(const std::string& path, const mrpt::maps::CMetricMap& model, const CSafetyGridMap& safety, const TimedPoses& poses)
{
	mrpt::opengl::COpenGLScene scene;
	auto maps = mrpt::opengl::CSetOfObjects::Create();
	safety.getVisualizationInto(*maps);
	model.getVisualizationInto(*maps);
	scene.insert(maps);
	auto path_lines = mrpt::opengl::CSetOfLines::Create();
	path_lines->setColor(1, 0, 0);
	path_lines->setLineWidth(2);
	for (size_t i = 1; i < poses.size(); ++i)
		path_lines->appendLine(poses[i - 1].pose.x(), poses[i - 1].pose.y(), 0.02, poses[i].pose.x(), poses[i].pose.y(), 0.02);
	scene.insert(path_lines);
	writeFileAtomically(path, [&](const std::string& tmp) {
		if (!scene.saveToFile(tmp)) throw std::runtime_error("cannot write '" + path + "'");
	});
}
}  // namespace

void MapBuilder::writeOutputs(const std::string& dir) const
{
	ensureWritableDirectory(dir);
	const int frames = framesProcessed();
	safety_->writeFiles(dir, p_.method, frames, frame_poses_);
	writeTum((fs::path(dir) / "trajectory.tum").string(), frame_poses_);
	const std::string bin = (fs::path(dir) / "safety_map.bin.gz").string();
	writeFileAtomically(bin, [&](const std::string& tmp) {
		mrpt::io::CFileGZOutputStream out(tmp);
		if (!out.fileOpenCorrectly()) throw std::runtime_error("cannot write '" + bin + "'");
		auto arch = mrpt::serialization::archiveFrom(out);
		arch << *safety_;
	});
	writeScene((fs::path(dir) / "scene.3Dscene").string(), model3D(), *safety_, frame_poses_);
	if (motion_)
	{
		// The motion cue's own outputs: motion_grid.png / motion_counts.png / motion_grid.yaml and
		// the potential drop-offs as instances (dropoffs_md.json).
		motion_->writeFiles(dir);
		safety::writeMotionDropOffs((fs::path(dir) / "dropoffs_md.json").string(), safety::motionDropOffInstances(*motion_));
	}
	if (!local_.labels.empty())
	{
		const std::string ldir = (fs::path(dir) / "local").string();
		SafetyMapData l = local_;
		l.method = p_.method;
		l.frames = frames;
		writeSafetyMap(ldir, l);
		writeSafetyMapPng((fs::path(ldir) / "safety_map.png").string(), l);
		writeCostmap(ldir, l);
	}
}
}  // namespace lsm::pipeline

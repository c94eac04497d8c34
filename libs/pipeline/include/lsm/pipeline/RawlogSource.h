#pragma once
/** @file RawlogSource.h
 * Reads a rawlog (observations-only or action/sensory-frame format) as one time-ordered stream of
 * observations, with external images resolved from `<rawlog stem>_Images/` (computed here; see
 * DESIGN §6 on MRPT 2.5.8's folder detection). A truncated or corrupt file stops the stream at
 * the last complete object and is reported by truncated() / problem(), never thrown.
 * Not thread-safe.
 */
#include <mrpt/obs/CObservation.h>

#include <deque>
#include <memory>
#include <string>

namespace lsm::pipeline
{
class RawlogSource
{
   public:
	/** Opens the file; throws std::runtime_error naming it if it is missing or not a rawlog. */
	explicit RawlogSource(const std::string& path);
	~RawlogSource();

	/** The next observation, or nullptr at the end (or at the first unreadable object). */
	mrpt::obs::CObservation::Ptr next();

	bool truncated() const { return truncated_; }
	/** What stopped the stream early (empty when it ended cleanly). */
	const std::string& problem() const { return problem_; }
	/** Objects read from the file so far (observations, sensory frames, actions). */
	size_t objectsRead() const { return objects_; }
	const std::string& imagesDir() const { return images_dir_; }

   private:
	bool readMore();
	struct Impl;
	std::unique_ptr<Impl> impl_;
	std::deque<mrpt::obs::CObservation::Ptr> pending_;
	std::string path_, images_dir_, problem_;
	bool truncated_ = false, ended_ = false;
	size_t objects_ = 0;
};

}  // namespace lsm::pipeline

#pragma once
/** @file YamlHelpers.h
 * Typed access to `mrpt::containers::yaml` nodes with errors that name the file, the key and the
 * line (`scene.yaml:12: key 'height': expected a number`). Used by scene and map-yaml readers.
 */
#include <mrpt/containers/yaml.h>

#include <string>
#include <vector>

namespace lsm
{
/** A yaml map node plus where it came from, for error messages. */
class YamlNode
{
   public:
	YamlNode(const mrpt::containers::yaml& node, std::string file, std::string path);

	/** Loads a whole file; throws naming the file (and the line of a syntax error) on a parse
	 * error. Redirects stderr while parsing (to catch the parser's diagnostics): do not call while
	 * other threads write to stderr. */
	static YamlNode loadFile(const std::string& file);

	bool has(const std::string& key) const;
	const mrpt::containers::yaml& raw() const { return node_; }
	const std::string& file() const { return file_; }
	/** "file:line: at 'path'": the prefix of every error message. */
	std::string where(const std::string& key = {}) const;
	[[noreturn]] void fail(const std::string& key, const std::string& msg) const;

	double getDouble(const std::string& key) const;
	double getDouble(const std::string& key, double def) const;
	int getInt(const std::string& key, int def) const;
	bool getBool(const std::string& key, bool def) const;
	std::string getString(const std::string& key) const;
	std::string getString(const std::string& key, const std::string& def) const;
	/** A sequence of numbers of exactly `n` entries (n = 0: any length). */
	std::vector<double> getVector(const std::string& key, size_t n = 0) const;
	/** A sequence of sequences of numbers, each of `n` entries. */
	std::vector<std::vector<double>> getMatrix(const std::string& key, size_t n) const;
	YamlNode child(const std::string& key) const;
	/** Children of a sequence node (each must be a map). */
	std::vector<YamlNode> sequence(const std::string& key) const;
	/** Keys of this map node. */
	std::vector<std::string> keys() const;
	/** Throws naming the first key that is not in `allowed` (catches typos in scene files). */
	void requireOnlyKeys(const std::vector<std::string>& allowed) const;

   private:
	int lineOf(const std::string& key) const;
	mrpt::containers::yaml node_;
	std::string file_, path_;
};

}  // namespace lsm

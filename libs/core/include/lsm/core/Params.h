#pragma once
/** @file Params.h
 * Parameter helpers for the nested `Parameters : mrpt::config::CLoadableOptions` of every lsm
 * algorithm: range checks and unknown-key detection, each error naming section and key.
 * Never replace a bad value by a default: throw.
 */
#include <stdexcept>
#include <string>
#include <vector>

namespace mrpt::config
{
class CConfigFileBase;
}

namespace lsm
{
/** Thrown for configuration errors; what() names the section and key. */
struct ConfigError : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

[[noreturn]] void throwConfigError(const std::string& section, const std::string& key, const std::string& msg);

/** Throws unless lo <= value <= hi. */
void requireInRange(const std::string& section, const std::string& key, double value, double lo, double hi);
/** Throws unless value > 0. */
void requirePositive(const std::string& section, const std::string& key, double value);
/** Throws unless value is one of `allowed` (the message lists them). */
void requireOneOf(const std::string& section, const std::string& key, const std::string& value, const std::vector<std::string>& allowed);

/** Throws naming the first key of `section` in `cfg` that is not in `known` (typos in .ini files). */
void requireKnownKeys(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::vector<std::string>& known);
/** `s` in ASCII lower case (MRPT's .ini section and key names are case-insensitive). */
std::string lowerAscii(std::string s);
/** Throws ConfigError naming `file`, the section, the key and both line numbers when the .ini text
 * sets a key twice in one section: MRPT keeps the last one silently, so an edit near the top of a
 * long file would have no effect. */
void requireNoDuplicateKeys(const std::string& ini_text, const std::string& file);
/** The text of the .ini file `path` (readTextFile), checked by requireNoDuplicateKeys. */
std::string readIniText(const std::string& path);
/** The first section of `cfg` (compared case-insensitively, as MRPT does) that is neither in
 * `known` nor starts with one of `prefixes`; "" if there is none. */
std::string firstUnknownSection(const mrpt::config::CConfigFileBase& cfg, const std::vector<std::string>& known, const std::vector<std::string>& prefixes = {});

/** One command-line override of an .ini value: SECTION/KEY=VALUE (SECTION.KEY=VALUE is accepted
 * too; the value may be empty). */
struct ConfigOverride
{
	std::string section, key, value;
	std::string text() const { return section + "/" + key + "=" + value; }
};
/** Parses one override; throws std::invalid_argument quoting it after `flag` when it is not of
 * that form. */
ConfigOverride parseConfigOverride(const std::string& text, const std::string& flag = "--set");
/** Writes the overrides into `cfg`, in order. A section `cfg` lacks (compared case-insensitively)
 * is an error naming the override and `where` (the configuration's file or files): a misspelt
 * section would be written and never read. Keys are written as given; a misspelt key is then
 * reported by the section's own loader (requireKnownKeys). */
void applyConfigOverrides(mrpt::config::CConfigFileBase& cfg, const std::vector<ConfigOverride>& overrides, const std::string& where,
						  const std::string& flag = "--set");

}  // namespace lsm

namespace lsm
{
/** @name Validated loading: the key keeps its current value if absent; a value that does not parse
 * completely as the variable's type throws ConfigError naming section and key. @{ */
void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, double& var);
void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, int& var);
void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, bool& var);
void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, std::string& var);
/** @} */
}  // namespace lsm

/** Loads member `var` from key "var" of `section` in `cfg` (both in scope). */
#define LSM_LOAD_PARAM(var) ::lsm::loadValue(cfg, section, #var, var)

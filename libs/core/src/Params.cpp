#include "lsm/core/Params.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace lsm
{
void throwConfigError(const std::string& section, const std::string& key, const std::string& msg)
{
	throw ConfigError("config [" + section + "] " + key + ": " + msg);
}

void requireInRange(const std::string& section, const std::string& key, double value, double lo, double hi)
{
	if (!(value >= lo && value <= hi))
	{
		std::ostringstream s;
		s << "value " << value << " is outside the valid range [" << lo << ", " << hi << "]";
		throwConfigError(section, key, s.str());
	}
}

void requireOneOf(const std::string& section, const std::string& key, const std::string& value, const std::vector<std::string>& allowed)
{
	if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
	std::string list;
	for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
	throwConfigError(section, key, "'" + value + "' is not one of " + list);
}

void requirePositive(const std::string& section, const std::string& key, double value)
{
	if (!(value > 0))
	{
		std::ostringstream s;
		s << "value " << value << " must be > 0";
		throwConfigError(section, key, s.str());
	}
}

std::string lowerAscii(std::string s)
{
	for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
	return s;
}

void requireNoDuplicateKeys(const std::string& ini_text, const std::string& file)
{
	auto trim = [](std::string s) {
		const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
		return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
	};
	const auto lower = lowerAscii;
	std::map<std::pair<std::string, std::string>, int> seen;  // (section, key) -> line
	std::istringstream in(ini_text);
	std::string raw, line, section;
	for (int n = 1, next = 1; std::getline(in, raw); n = ++next)
	{
		// MRPT joins a line ending in a backslash with the next one before parsing.
		line = raw;
		while (!line.empty() && line.back() == '\\' && std::getline(in, raw)) line.pop_back(), line += raw, ++next;
		const std::string t = trim(line.substr(0, line.find_first_of(";#")));
		if (t.empty()) continue;
		if (t.front() == '[' && t.back() == ']')
		{
			section = lower(trim(t.substr(1, t.size() - 2)));
			continue;
		}
		const auto eq = t.find('=');
		if (eq == std::string::npos) continue;
		const std::string key = lower(trim(t.substr(0, eq)));
		const auto [it, fresh] = seen.emplace(std::make_pair(section, key), n);
		if (!fresh)
			throw ConfigError("config '" + file + "': [" + section + "] " + key + " is set twice (lines " + std::to_string(it->second) + " and " +
							  std::to_string(n) + "); MRPT would keep the last one");
	}
}

std::string readIniText(const std::string& path)
{
	std::string text = readTextFile(path);
	requireNoDuplicateKeys(text, path);
	return text;
}

std::string firstUnknownSection(const mrpt::config::CConfigFileBase& cfg, const std::vector<std::string>& known, const std::vector<std::string>& prefixes)
{
	std::vector<std::string> sections;
	cfg.getAllSections(sections);
	for (const auto& section : sections)
	{
		const std::string s = lowerAscii(section);
		if (s.empty() || std::any_of(known.begin(), known.end(), [&](const std::string& k) { return lowerAscii(k) == s; })) continue;
		if (std::any_of(prefixes.begin(), prefixes.end(), [&](const std::string& p) { return s.rfind(lowerAscii(p), 0) == 0; })) continue;
		return section;
	}
	return "";
}

void requireKnownKeys(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::vector<std::string>& known)
{
	std::vector<std::string> keys;
	cfg.getAllKeys(section, keys);
	for (auto k : keys)
	{
		// MRPT's CConfigFileMemory::write() with padding stores the padded name as the key.
		k.erase(k.find_last_not_of(" \t") + 1);
		if (std::find(known.begin(), known.end(), k) == known.end()) throwConfigError(section, k, "unknown key");
	}
}
}  // namespace lsm

namespace lsm
{
namespace
{
bool rawValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, std::string& out)
{
	if (!cfg.keyExists(section, key)) return false;
	out = cfg.read_string(section, key, "", false);
	const auto b = out.find_first_not_of(" \t"), e = out.find_last_not_of(" \t");
	out = b == std::string::npos ? std::string() : out.substr(b, e - b + 1);
	return true;
}
}  // namespace

void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, double& var)
{
	std::string s;
	if (!rawValue(cfg, section, key, s)) return;
	size_t used = 0;
	try
	{
		var = std::stod(s, &used);
	}
	catch (const std::exception&)
	{
		used = 0;
	}
	if (s.empty() || used != s.size()) throwConfigError(section, key, "expected a number, found '" + s + "'");
}

void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, int& var)
{
	double d = var;
	loadValue(cfg, section, key, d);
	if (d != static_cast<double>(static_cast<int>(d))) throwConfigError(section, key, "expected a whole number");
	var = static_cast<int>(d);
}

void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, bool& var)
{
	std::string s;
	if (!rawValue(cfg, section, key, s)) return;
	if (s == "true" || s == "1" || s == "yes") var = true;
	else if (s == "false" || s == "0" || s == "no") var = false;
	else throwConfigError(section, key, "expected true or false, found '" + s + "'");
}

void loadValue(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& key, std::string& var)
{
	std::string s;
	if (rawValue(cfg, section, key, s)) var = s;
}

ConfigOverride parseConfigOverride(const std::string& text, const std::string& flag)
{
	const auto eq = text.find('=');
	const std::string lhs = text.substr(0, eq);
	auto sep = lhs.find('/');
	if (sep == std::string::npos) sep = lhs.find('.');
	if (eq == std::string::npos || sep == std::string::npos || sep == 0 || sep + 1 >= lhs.size())
		throw std::invalid_argument(flag + " '" + text + "': expected SECTION/KEY=VALUE");
	return {lhs.substr(0, sep), lhs.substr(sep + 1), text.substr(eq + 1)};
}

void applyConfigOverrides(mrpt::config::CConfigFileBase& cfg, const std::vector<ConfigOverride>& overrides, const std::string& where, const std::string& flag)
{
	std::vector<std::string> known;
	cfg.getAllSections(known);
	for (auto& k : known) k = lowerAscii(k);
	for (const auto& o : overrides)
	{
		if (std::find(known.begin(), known.end(), lowerAscii(o.section)) == known.end())
			throw std::runtime_error(flag + " " + o.text() + ": no section [" + o.section + "] in " + where);
		cfg.write(o.section, o.key, o.value);
	}
}

}  // namespace lsm

#include "lsm/core/YamlHelpers.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <stdexcept>

#include "lsm/core/FileUtils.h"

namespace lsm
{
using mrpt::containers::yaml;

YamlNode::YamlNode(const yaml& node, std::string file, std::string path)
	: node_(node), file_(std::move(file)), path_(std::move(path))
{
}

namespace
{
/** Parses `text` into `y` and returns what the parser printed on stderr. MRPT 2.5.8's yaml
 * (libfyaml) reports many syntax errors, e.g. an unclosed '{', only there and returns the
 * document parsed so far, so the diagnostics are the only sign of the error. */
std::string parseCapturingStderr(const std::string& text, yaml& y)
{
	std::fflush(stderr);
	std::FILE* tmp = std::tmpfile();
	const int saved = tmp ? ::dup(STDERR_FILENO) : -1;
	if (saved < 0 || ::dup2(::fileno(tmp), STDERR_FILENO) < 0)
	{
		if (tmp) std::fclose(tmp);
		if (saved >= 0) ::close(saved);
		y.loadFromText(text);
		return {};
	}
	auto restoreAndRead = [&] {
		std::fflush(stderr);
		::dup2(saved, STDERR_FILENO);
		::close(saved);
		std::string out;
		std::rewind(tmp);
		for (int c; (c = std::fgetc(tmp)) != EOF;) out += static_cast<char>(c);
		std::fclose(tmp);
		return out;
	};
	try
	{
		y.loadFromText(text);
	}
	catch (...)
	{
		const std::string out = restoreAndRead();
		if (out.find("error:") != std::string::npos) return out;	// the parser's own message is clearer
		throw;
	}
	return restoreAndRead();
}
}  // namespace

YamlNode YamlNode::loadFile(const std::string& file)
{
	const std::string text = readTextFile(file);
	yaml y;
	std::string diag;
	try
	{
		diag = parseCapturingStderr(text, y);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error("cannot parse YAML file '" + file + "': " + e.what());
	}
	if (diag.find("error:") != std::string::npos)
	{
		// "<memory-@0x..-0x..>:3:3: error: ..." -> "file:3:3: error: ..." (first line only).
		const std::string first = diag.substr(0, diag.find('\n'));
		throw std::runtime_error("cannot parse YAML file '" + file + "': " + std::regex_replace(first, std::regex("<memory-@[^>]*>"), file));
	}
	if (!diag.empty()) std::fputs(diag.c_str(), stderr);  // warnings: pass them on
	if (!y.isMap()) throw std::runtime_error("YAML file '" + file + "': the top level must be a map of keys");
	return YamlNode(y, file, "");
}

int YamlNode::lineOf(const std::string& key) const
{
	if (!node_.isMap()) return node_.node().marks.line + 1;
	for (const auto& kv : node_.asMap())
	{
		if (kv.first.isScalar() && kv.first.as<std::string>() == key) return kv.first.marks.line + 1;
	}
	return node_.node().marks.line + 1;
}

std::string YamlNode::where(const std::string& key) const
{
	std::string full = path_;
	if (!key.empty()) full += (full.empty() ? "" : ".") + key;
	return file_ + ":" + std::to_string(lineOf(key)) + ": key '" + full + "'";
}

void YamlNode::fail(const std::string& key, const std::string& msg) const
{
	throw std::runtime_error(where(key) + ": " + msg);
}

bool YamlNode::has(const std::string& key) const { return node_.isMap() && node_.has(key); }

namespace
{
double toDouble(const yaml& v, const YamlNode& n, const std::string& key)
{
	try
	{
		if (!v.isScalar()) n.fail(key, "expected a number, found a " + v.node().typeName());
		const std::string s = v.as<std::string>();
		size_t used = 0;
		const double d = std::stod(s, &used);
		if (used != s.size()) n.fail(key, "expected a number, found '" + s + "'");
		return d;
	}
	catch (const std::logic_error&)  // std::stod: invalid_argument or out_of_range ("1e999")
	{
		n.fail(key, "expected a number, found '" + v.as<std::string>() + "'");
	}
}
}  // namespace

double YamlNode::getDouble(const std::string& key) const
{
	if (!has(key)) fail(key, "missing (required)");
	return toDouble(node_[key], *this, key);
}
double YamlNode::getDouble(const std::string& key, double def) const { return has(key) ? getDouble(key) : def; }
int YamlNode::getInt(const std::string& key, int def) const
{
	if (!has(key)) return def;
	const double d = getDouble(key);
	if (d != static_cast<int>(d)) fail(key, "expected a whole number");
	return static_cast<int>(d);
}
bool YamlNode::getBool(const std::string& key, bool def) const
{
	if (!has(key)) return def;
	const std::string s = getString(key);
	if (s == "true" || s == "1" || s == "yes") return true;
	if (s == "false" || s == "0" || s == "no") return false;
	fail(key, "expected true or false, found '" + s + "'");
}
std::string YamlNode::getString(const std::string& key) const
{
	if (!has(key)) fail(key, "missing (required)");
	const yaml v = node_[key];
	if (!v.isScalar()) fail(key, "expected a scalar value");
	return v.as<std::string>();
}
std::string YamlNode::getString(const std::string& key, const std::string& def) const
{
	return has(key) ? getString(key) : def;
}
std::vector<double> YamlNode::getVector(const std::string& key, size_t n) const
{
	if (!has(key)) fail(key, "missing (required)");
	const yaml v = node_[key];
	if (!v.isSequence()) fail(key, "expected a list of numbers like [1, 2]");
	std::vector<double> out;
	for (const auto& e : v.asSequence()) out.push_back(toDouble(yaml(e), *this, key));
	if (n && out.size() != n) fail(key, "expected " + std::to_string(n) + " numbers, found " + std::to_string(out.size()));
	return out;
}
std::vector<std::vector<double>> YamlNode::getMatrix(const std::string& key, size_t n) const
{
	if (!has(key)) fail(key, "missing (required)");
	const yaml v = node_[key];
	if (!v.isSequence()) fail(key, "expected a list of [..] entries");
	std::vector<std::vector<double>> out;
	for (const auto& row : v.asSequence())
	{
		const yaml r(row);
		if (!r.isSequence()) fail(key, "expected a list of [..] entries");
		std::vector<double> vals;
		for (const auto& e : r.asSequence()) vals.push_back(toDouble(yaml(e), *this, key));
		if (vals.size() != n) fail(key, "each entry needs " + std::to_string(n) + " numbers");
		out.push_back(vals);
	}
	return out;
}
YamlNode YamlNode::child(const std::string& key) const
{
	if (!has(key)) fail(key, "missing (required)");
	const yaml v = node_[key];
	if (!v.isMap()) fail(key, "expected a map of keys");
	return YamlNode(v, file_, path_.empty() ? key : path_ + "." + key);
}
std::vector<YamlNode> YamlNode::sequence(const std::string& key) const
{
	std::vector<YamlNode> out;
	if (!has(key)) return out;
	const yaml v = node_[key];
	if (!v.isSequence()) fail(key, "expected a list");
	int i = 0;
	for (const auto& e : v.asSequence())
	{
		const yaml ye(e);
		const std::string p = (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(i++) + "]";
		if (!ye.isMap()) throw std::runtime_error(file_ + ":" + std::to_string(e.marks.line + 1) + ": " + p + ": expected a map of keys");
		out.emplace_back(ye, file_, p);
	}
	return out;
}
std::vector<std::string> YamlNode::keys() const
{
	std::vector<std::string> out;
	if (!node_.isMap()) return out;
	for (const auto& kv : node_.asMap()) out.push_back(kv.first.as<std::string>());
	return out;
}
void YamlNode::requireOnlyKeys(const std::vector<std::string>& allowed) const
{
	for (const auto& k : keys())
		if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
		{
			std::string list;
			for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
			fail(k, "unknown key (allowed here: " + list + ")");
		}
}
}  // namespace lsm

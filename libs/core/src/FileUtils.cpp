#include "lsm/core/FileUtils.h"

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace lsm
{
void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& writer)
{
	const fs::path p(path);
	// Keep the extension: writers such as cv::imwrite choose the format from it.
	const std::string tmp = (p.parent_path() / ("." + p.stem().string() + ".tmp" + std::to_string(::getpid()) +
												   p.extension().string()))
								.string();
	try
	{
		writer(tmp);
		std::error_code ec;
		fs::rename(tmp, path, ec);
		if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
	}
	catch (...)
	{
		std::error_code ec;
		fs::remove(tmp, ec);
		throw;
	}
}

void writeTextFileAtomically(const std::string& path, const std::string& text)
{
	writeFileAtomically(path, [&](const std::string& tmp) {
		std::ofstream f(tmp);
		if (!f) throw std::runtime_error("cannot open '" + path + "' for writing");
		f << text;
		f.close();
		if (!f) throw std::runtime_error("error writing '" + path + "'");
	});
}

void ensureWritableDirectory(const std::string& dir)
{
	std::error_code ec;
	fs::create_directories(dir, ec);
	if (ec || !fs::is_directory(dir))
		throw std::runtime_error("cannot create output folder '" + dir + "'" + (ec ? ": " + ec.message() : ""));
	if (::access(dir.c_str(), W_OK) != 0) throw std::runtime_error("output folder '" + dir + "' is not writable");
}

std::string readTextFile(const std::string& path)
{
	std::ifstream f(path);
	if (!f) throw std::runtime_error("cannot open '" + path + "'");
	std::stringstream ss;
	ss << f.rdbuf();
	return ss.str();
}
std::string shippedFile(const std::string& compiled, const std::string& relative, const std::string& exe)
{
	std::error_code ec;
	if (fs::exists(compiled, ec)) return compiled;
	const fs::path self = exe.empty() ? fs::read_symlink("/proc/self/exe", ec) : fs::path(exe);
	if (self.empty()) return compiled;
	const fs::path dir = self.parent_path();
	for (const fs::path& c : {dir / ".." / ".." / relative, dir / ".." / "share" / "lsm" / relative})
		if (fs::exists(c, ec)) return fs::weakly_canonical(c, ec).string();
	return compiled;
}
bool hasImageExtension(const fs::path& p)
{
	static const std::set<std::string> ext = {".png", ".jpg", ".jpeg", ".ppm", ".pgm", ".bmp", ".tif", ".tiff"};
	std::string e = p.extension().string();
	for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
	return ext.count(e) > 0;
}
}  // namespace lsm

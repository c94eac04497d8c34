#pragma once
/** @file FileUtils.h  Small file helpers: atomic writes, folder creation. */
#include <filesystem>
#include <functional>
#include <string>

namespace lsm
{
/** Calls `writer(tmp_path)` then renames tmp_path to `path`; on any exception the temporary file
 * is removed and the exception is rethrown, so `path` is either complete or untouched. */
void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& writer);

/** Writes a text file atomically. */
void writeTextFileAtomically(const std::string& path, const std::string& text);

/** Creates `dir` and its parents; throws std::runtime_error naming the folder if it cannot be
 * created or is not writable. */
void ensureWritableDirectory(const std::string& dir);

/** Reads a whole text file; throws naming the file. */
std::string readTextFile(const std::string& path);

/** Whether `p` has an image file extension lsm reads or writes (.png, .jpg, .jpeg, .ppm, .pgm,
 * .bmp, .tif, .tiff; any case). */
bool hasImageExtension(const std::filesystem::path& p);

/** A shipped default file (e.g. config/build-cs.ini): `compiled` (the source tree's path, compiled
 * into the app) if it exists, else `<exe dir>/../../<relative>` (the source tree beside a build
 * folder that was moved with it), else `<exe dir>/../share/lsm/<relative>`; `compiled` if none
 * exists (the app's error then names it). `exe` = the running binary ("" = /proc/self/exe). */
std::string shippedFile(const std::string& compiled, const std::string& relative, const std::string& exe = "");

}  // namespace lsm

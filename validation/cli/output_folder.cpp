// The --out folder: manifest, staging, commit (see output_folder.hpp).

#include "output_folder.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace fs = std::filesystem;

namespace walters::cli {

namespace {

// A manifest entry must be a plain relative path below the folder.
bool safe_relative(const std::string& rel) {
  if (rel.empty() || rel == OutputFolder::manifest_name) return false;
  const fs::path p(rel);
  if (p.is_absolute() || p.lexically_normal().generic_string() != rel) return false;
  for (const auto& part : p)
    if (part == ".." || part == "." || part.empty()) return false;
  return true;
}

} // namespace

OutputFolder::OutputFolder(const fs::path& out, const fs::path& case_file) : out_(out) {
  std::error_code ec;
  dir_ = fs::weakly_canonical(fs::absolute(out), ec);
  if (ec) throw OutputError("--out " + out.string() + ": " + ec.message());
  const auto st = fs::symlink_status(dir_, ec);
  if (fs::exists(st) && !fs::is_directory(fs::status(dir_, ec)))
    throw OutputError("--out " + out.string() + " exists and is not a folder; nothing written");
  const fs::path cf = fs::weakly_canonical(fs::absolute(case_file), ec);
  const fs::path rel = cf.lexically_relative(dir_);
  if (!rel.empty() && *rel.begin() != "..")
    throw OutputError("--out " + out.string() + " holds the case file " + case_file.string() +
                      "; a run replaces files in --out, so choose a folder outside it; nothing written");
  if (!fs::is_directory(dir_, ec)) return;
  const fs::path manifest = dir_ / manifest_name;
  if (fs::exists(manifest, ec)) {
    std::ifstream in(manifest);
    if (!in) throw OutputError("--out " + out.string() + ": cannot read " + (out / manifest_name).string());
    int line_no = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_no;
      if (line.empty() || line.front() == '#') continue;
      if (!safe_relative(line))
        throw OutputError((out / manifest_name).string() + ":" + std::to_string(line_no) +
                          ": not a file walters writes (\"" + line + "\"); this is not a walters manifest; nothing written");
      previous_.insert(line);
    }
    return;
  }
  if (!fs::is_empty(dir_, ec))
    throw OutputError("--out " + out.string() + " is a folder that is not empty and has no " + manifest_name +
                      " (walters did not write it); nothing written: choose a new or empty folder");
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  if (created_dir_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

void OutputFolder::ensure_staging() {
  if (!staging_.empty()) return;
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    fs::create_directories(dir_, ec);
    if (ec) throw OutputError("--out " + out_.string() + ": cannot create the folder: " + ec.message());
    created_dir_ = true;
  }
  for (int attempt = 0;; ++attempt) {
    const fs::path s = dir_ / (".walters-staging-" + std::to_string(::getpid()) + "-" + std::to_string(attempt));
    if (fs::create_directory(s, ec)) {
      staging_ = s;
      return;
    }
    if (ec || attempt > 100) throw OutputError("--out " + out_.string() + ": cannot write into the folder: " + ec.message());
  }
}

fs::path OutputFolder::stage(const std::string& relative) {
  ensure_staging();
  staged_.insert(relative);
  const fs::path p = staging_ / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) throw OutputError("--out " + out_.string() + ": cannot write " + shown(relative) + ": " + ec.message());
  return p;
}

void OutputFolder::unstage(const std::string& relative) {
  staged_.erase(relative);
  std::error_code ec;
  fs::remove(staging_ / relative, ec);
}

std::string OutputFolder::shown(const std::string& relative) const { return (out_ / relative).string(); }

void OutputFolder::commit() {
  ensure_staging();
  std::error_code ec;
  // 1. Nothing may collide with a file that is not walters's.
  for (const auto& rel : staged_) {
    fs::path prefix;
    const fs::path rp(rel);
    for (auto it = rp.begin(); it != rp.end(); ++it) {
      prefix /= *it;
      const bool last = std::next(it) == rp.end();
      const fs::path target = dir_ / prefix;
      const auto st = fs::symlink_status(target, ec);
      if (!fs::exists(st)) break;
      if (!last && !fs::is_directory(st))
        throw OutputError(shown(prefix.generic_string()) + " exists and is not a folder; nothing written");
      if (last && (!previous_.count(rel) || fs::is_directory(st)))
        throw OutputError(shown(rel) + " exists and walters did not write it (it is not in " + shown(manifest_name) +
                          "); nothing written");
    }
  }
  // 2. Move the new files into place, 3. remove the previous run's files not written again.
  try {
    for (const auto& rel : staged_) {
      const fs::path target = dir_ / rel;
      fs::create_directories(target.parent_path());
      fs::rename(staging_ / rel, target);
    }
    for (const auto& rel : previous_) {
      if (staged_.count(rel)) continue;
      const fs::path target = dir_ / rel;
      const auto st = fs::symlink_status(target, ec);
      if (fs::is_regular_file(st) || fs::is_symlink(st)) fs::remove(target, ec);
      for (fs::path d = target.parent_path(); d != dir_ && d.string().size() > dir_.string().size(); d = d.parent_path())
        if (!fs::is_empty(d, ec) || !fs::remove(d, ec)) break;
    }
    {
      std::ofstream m(staging_ / manifest_name);
      m << "# Files written by the last `walters run` into this folder; a later run replaces exactly these.\n";
      for (const auto& rel : staged_) m << rel << '\n';
      if (!m) throw OutputError("cannot write " + shown(manifest_name));
    }
    fs::rename(staging_ / manifest_name, dir_ / manifest_name);
  } catch (const fs::filesystem_error& e) {
    throw OutputError("--out " + out_.string() + ": " + e.code().message() + " while moving the results into place");
  }
  fs::remove_all(staging_, ec);
  committed_ = true;
}

} // namespace walters::cli

#pragma once
// The --out folder of `walters run`: it must be new, empty, or a folder walters wrote (it holds
// the manifest walters-manifest.txt listing the files of that run). Only files of the previous
// manifest are replaced or removed; anything else in the folder is the user's and is never
// touched. A run writes into a hidden staging folder inside --out and moves its files into
// place at commit(); before that nothing of the user's is touched.

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

namespace walters::cli {

/// An output or I/O problem (exit status 4 of the command).
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class OutputFolder {
public:
  static constexpr const char* manifest_name = "walters-manifest.txt";

  /// Checks that `out` may be written and that `case_file` does not lie inside it; throws
  /// OutputError (nothing touched) otherwise. Creates nothing yet.
  OutputFolder(const std::filesystem::path& out, const std::filesystem::path& case_file);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  /// Removes the staging folder (and --out itself if this run created it and it is empty)
  /// unless commit() succeeded.
  ~OutputFolder();

  /// Where to write the file `relative` (e.g. "figures/gust_response.csv") before commit();
  /// records it in the new manifest. Creates the staging folder on first use.
  std::filesystem::path stage(const std::string& relative);
  /// The staging folder (for tools that write several staged files themselves).
  [[nodiscard]] const std::filesystem::path& staging() const { return staging_; }
  /// Forgets a staged file (e.g. a figure that could not be rendered).
  void unstage(const std::string& relative);
  /// Moves every staged file into place, removes the files of the previous manifest that this
  /// run did not write, and writes the new manifest. Throws OutputError, touching nothing of
  /// the user's, if a staged name collides with a file that is not in the previous manifest.
  void commit();
  /// `relative` as the user sees it (under --out), for messages.
  [[nodiscard]] std::string shown(const std::string& relative) const;

private:
  void ensure_staging();
  std::filesystem::path out_;     // as given
  std::filesystem::path dir_;     // absolute, normalised
  std::filesystem::path staging_;
  std::set<std::string> previous_, staged_;
  bool created_dir_ = false, committed_ = false;
};

} // namespace walters::cli

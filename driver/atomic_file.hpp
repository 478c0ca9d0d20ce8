#pragma once
// Output files that are never seen half-written. The bytes go to an unnamed file in the
// destination folder (O_TMPFILE), which gets a name only when complete: first a staging
// name, then the final one by rename, so a run killed at any moment (even by SIGKILL)
// leaves only complete files. Where the file system lacks O_TMPFILE the bytes go to a
// named ".partial" file instead; remove_stale_staging_files() clears either kind.
#include <cstddef>
#include <string>

namespace sphfrac {

void write_bytes_atomically(const std::string& path, const void* data, std::size_t size);
void write_text_atomically(const std::string& path, const std::string& text);
// A file written in place under a staging name (by parallel HDF5): synced to disk, then
// renamed to `path`.
void rename_durably(const std::string& staged, const std::string& path);

// Removes what an earlier, killed run may have left in folder: "*.partial" files and
// complete "*.staged" files that were not yet renamed. Returns how many were removed.
int remove_stale_staging_files(const std::string& folder);

}  // namespace sphfrac

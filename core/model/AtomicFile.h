#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace tmsarch {

// Writes `contents` to a temporary file beside `path` and renames it over
// `path`, so a reader never sees a half-written file and a failed write
// leaves the old file intact. Throws InputError naming the file and the
// system's reason (a full disk, a read-only folder) on failure.
// The data reaches the disk (fsync) before the rename and the folder's entry
// after it, so a crash or power loss leaves the old file or the new one,
// never an empty one (docs/method.md#faults).
void writeFileAtomically(const std::string& path, std::string_view contents);

// The same replacement through a temporary file, safe against a killed
// process (the kernel holds the data once the rename returns), but without
// the two flushes: the file reaches the disk at the next syncFileSystem()
// of its file system. For many files whose durability one later marker
// vouches for (a study's time series before its journal record or its
// run.json): one flush of the file system costs a fraction of thousands.
void writeFileDeferringSync(const std::string& path, std::string_view contents);

// Flushes every file written on the file system holding `folder` (syncfs(2)).
// Throws InputError naming the folder and errno on failure.
void syncFileSystem(const std::string& folder);

// Flushes a folder's entries (files created, renamed or removed in it) to the
// disk. Throws InputError naming the folder and errno on failure. File
// systems that cannot sync a folder (EINVAL) are not an error.
void syncFolder(const std::string& folder);

// Flushes a written file's data to the disk; throws like syncFolder.
void syncFile(const std::string& path);

// Fault injection for the tests (docs/method.md#faults): while non-zero,
// every fsync of writeFileAtomically and syncFolder fails with this errno.
void failSyncsForTest(int errorNumber);

// Input files of every kind (architectures, drive cycles) are far smaller
// than this; a larger one is the wrong file and is refused before it is
// read (docs/method.md#faults).
constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;

// Reads a whole regular file of at most `maxBytes`; throws InputError naming
// the file when it is missing, a folder, not a regular file (a device such as
// /dev/zero, a pipe, a socket), too large, or unreadable.
std::string readFile(const std::string& path, const char* what = "file", std::uintmax_t maxBytes = kMaxInputFileBytes);

// "No space left on device (ENOSPC)": the reason behind a failed system
// call, for messages.
std::string systemReason(int errorNumber);

}  // namespace tmsarch

#pragma once
// The rosbag2 storages this reader and writer know: the storage_identifier of metadata.yaml, and
// the extension of the storage files. One table for the reader, the writers and the command
// line's --storage.

#include <array>

#include "core/named_values.h"

namespace tacsim::rosbag {

enum class BagStorage { kSqlite3, kMcap };

struct BagStorageRow {
  BagStorage value;
  const char* name;  ///< rosbag2's storage_identifier
  const char* doc;
  const char* extension;  ///< of its storage files
};

inline constexpr std::array<BagStorageRow, 2> kBagStorages = {{
    {BagStorage::kSqlite3, "sqlite3", "rosbag2's default: an SQLite 3 database", ".db3"},
    {BagStorage::kMcap, "mcap", "an MCAP file (rosbag2_storage_mcap)", ".mcap"},
}};
static_assert(RowsAreIndexed(kBagStorages), "kBagStorages: one row per BagStorage");

inline const char* ToString(BagStorage storage) { return NameOf(kBagStorages, storage); }

}  // namespace tacsim::rosbag

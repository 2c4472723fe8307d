#include "rosbag/bag.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>

#include "rosbag/bag_storage.h"
#include "rosbag/mcap.h"
#include "rosbag/sqlite_storage.h"

namespace tacsim::rosbag {
namespace fs = std::filesystem;
namespace {

struct Stop {};  // thrown through a storage reader when the caller's callback returns false

// natural order: runs of digits compare by value, so bag_2 comes before bag_10
bool NaturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      std::string da = a.substr(i, i2 - i), db = b.substr(j, j2 - j);
      da.erase(0, std::min(da.find_first_not_of('0'), da.size()));
      db.erase(0, std::min(db.find_first_not_of('0'), db.size()));
      if (da.size() != db.size()) return da.size() < db.size();
      if (da != db) return da < db;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

// "sqlite3" or "mcap" from the extension, else from the first bytes; "" when neither
std::string StorageOfFile(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  for (const BagStorageRow& storage : kBagStorages) {
    if (ext == storage.extension) return storage.name;
  }
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof(head));
  if (in.gcount() >= 8 && std::string(head, 8) == std::string("\x89MCAP0\r\n", 8)) {
    return ToString(BagStorage::kMcap);
  }
  if (in.gcount() == 16 && std::string(head, 16) == std::string("SQLite format 3\0", 16)) {
    return ToString(BagStorage::kSqlite3);
  }
  return "";
}

std::string Scalar(const YAML::Node& node, const char* key, const std::string& file) {
  const YAML::Node v = node[key];
  if (!v) return "";
  if (!v.IsScalar()) throw BagError(file + ": " + key + " is not a scalar");
  return v.as<std::string>();
}

}  // namespace

TopicInfo* Bag::Intern(const std::string& name, const std::string& type,
                       const std::string& format) {
  for (TopicInfo& t : topics_) {
    if (t.name != name) continue;
    // the first declaration stands: metadata.yaml's over the storage's (as rosbag2 reads them)
    if (t.type.empty()) t.type = type;
    if (t.serialization_format.empty()) t.serialization_format = format;
    return &t;
  }
  topics_.push_back(TopicInfo{name, type, format, 0});
  return &topics_.back();
}

const TopicInfo* Bag::FindTopic(const std::string& name) const {
  for (const TopicInfo& t : topics_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

Bag Bag::Open(const std::string& given) {
  Bag bag;
  std::error_code ec;
  // a bag's metadata.yaml stands for its folder
  const bool is_metadata =
      fs::path(given).filename() == "metadata.yaml" && fs::is_regular_file(given, ec);
  const std::string path =
      !is_metadata ? given
                   : (fs::path(given).has_parent_path() ? fs::path(given).parent_path().string()
                                                        : std::string("."));
  bag.path_ = path;
  if (!fs::exists(path, ec)) throw BagError(path + ": no such file or folder");
  if (!fs::is_directory(path, ec)) {
    bag.storage_id_ = StorageOfFile(path);
    if (bag.storage_id_.empty()) {
      throw BagError(path + ": neither a rosbag2 bag folder nor a .db3 or .mcap storage file");
    }
    bag.files_.push_back(path);
    return bag;
  }
  const fs::path metadata = fs::path(path) / "metadata.yaml";
  if (fs::exists(metadata, ec)) {
    bag.ReadMetadata(path);
  } else {
    bag.ListStorageFiles(path);
  }
  return bag;
}

void Bag::ReadMetadata(const std::string& path) {
  const fs::path dir(path);
  std::error_code ec;
  const std::string meta = (dir / "metadata.yaml").string();
  has_metadata_ = true;
  YAML::Node root;
  try {
    root = YAML::LoadFile(meta);
  } catch (const YAML::Exception& e) {
    throw BagError(meta + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const YAML::Node info = root["rosbag2_bagfile_information"];
  if (!info || !info.IsMap()) {
    throw BagError(meta + ": no rosbag2_bagfile_information map (not a rosbag2 metadata file)");
  }
  try {
    storage_id_ = Scalar(info, "storage_identifier", meta);
    if (!IsNameOf(kBagStorages, storage_id_)) {
      throw BagError(meta + ": unknown storage id '" + storage_id_ +
                     "' (supported: " + JoinNames(kBagStorages, ", ") + ")");
    }
    const std::string compression = Scalar(info, "compression_format", meta);
    if (!compression.empty()) {
      throw BagError(meta + ": compressed bag (compression_format '" + compression +
                     "', compression_mode '" + Scalar(info, "compression_mode", meta) +
                     "') is not supported; decompress it with ros2 bag convert");
    }
    const YAML::Node files = info["relative_file_paths"];
    if (!files || !files.IsSequence() || files.size() == 0) {
      throw BagError(meta + ": relative_file_paths lists no file");
    }
    for (const YAML::Node& f : files) {
      const fs::path rel(f.as<std::string>());
      fs::path full = dir / rel;
      // older rosbag2 versions wrote the paths with the bag folder's name in front
      if (!fs::exists(full, ec)) full = dir / rel.filename();
      if (!fs::exists(full, ec)) {
        throw BagError(meta + ": relative_file_paths lists " + rel.string() +
                       ", which does not exist");
      }
      files_.push_back(full.string());
    }
    const YAML::Node topics = info["topics_with_message_count"];
    if (topics && topics.IsSequence()) {
      for (const YAML::Node& t : topics) {
        const YAML::Node m = t["topic_metadata"];
        if (!m || !m.IsMap()) throw BagError(meta + ": a topic without topic_metadata");
        TopicInfo* topic = Intern(Scalar(m, "name", meta), Scalar(m, "type", meta),
                                  Scalar(m, "serialization_format", meta));
        if (t["message_count"]) topic->message_count = t["message_count"].as<std::uint64_t>();
      }
    }
    if (info["message_count"]) message_count_ = info["message_count"].as<std::uint64_t>();
  } catch (const YAML::Exception& e) {
    throw BagError(meta + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

void Bag::ListStorageFiles(const std::string& path) {
  const fs::path dir(path);
  std::error_code ec;
  // no metadata.yaml: a split bag left unindexed; every storage file of the folder in name order
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file(ec) && (ext == ".db3" || ext == ".mcap")) {
      names.push_back(e.path().filename().string());
    }
  }
  if (ec) throw BagError(path + ": cannot list the folder: " + ec.message());
  if (names.empty()) {
    throw BagError(path + ": a folder with neither metadata.yaml nor a .db3 or .mcap file");
  }
  std::sort(names.begin(), names.end(), NaturalLess);
  for (const std::string& n : names) {
    const std::string full = (dir / n).string();
    const std::string storage = StorageOfFile(full);
    if (!storage_id_.empty() && storage != storage_id_) {
      throw BagError(path + ": holds both .db3 and .mcap files and no metadata.yaml to choose");
    }
    storage_id_ = storage;
    files_.push_back(full);
  }
}

void Bag::ForEachMessage(const std::function<bool(const BagMessage&)>& fn) {
  for (const std::string& file : files_) {
    BagMessage out;
    out.file = &file;
    try {
      if (ValueOf(kBagStorages, storage_id_) == BagStorage::kSqlite3) {
        std::map<const SqliteTopic*, TopicInfo*> topic_of;
        ReadSqliteFile(
            file,
            [&](const SqliteTopic& t) {
              topic_of[&t] = Intern(t.name, t.type, t.serialization_format);
            },
            [&](const SqliteMessage& m) {
              out.topic = topic_of.at(m.topic);
              out.log_time_ns = m.timestamp_ns;
              out.data = m.data;
              out.size = m.size;
              if (!fn(out)) throw Stop{};
            });
      } else {
        std::map<const std::string*, TopicInfo*> topic_of;
        ReadMcapFile(
            file,
            [&](const McapChannel& c) {
              topic_of[&c.topic] = Intern(c.topic, c.schema_name, c.message_encoding);
            },
            [&](const McapMessage& m) {
              out.topic = topic_of.at(m.topic);
              out.log_time_ns = static_cast<std::int64_t>(m.log_time_ns);
              out.data = m.data;
              out.size = m.size;
              if (!fn(out)) throw Stop{};
            });
      }
    } catch (const Stop&) {
      return;
    }
  }
}

void Bag::Scan() {
  for (TopicInfo& t : topics_) t.message_count = 0;
  message_count_ = 0;
  start_ns_.reset();
  end_ns_.reset();
  ForEachMessage([&](const BagMessage& m) {
    ++const_cast<TopicInfo*>(m.topic)->message_count;
    ++message_count_;
    if (!start_ns_ || m.log_time_ns < *start_ns_) start_ns_ = m.log_time_ns;
    if (!end_ns_ || m.log_time_ns > *end_ns_) end_ns_ = m.log_time_ns;
    return true;
  });
}

void RequireCdr(const BagMessage& message, const std::string& type) {
  const TopicInfo& t = *message.topic;
  if (t.serialization_format != "cdr") {
    throw BagError(*message.file + ": topic " + t.name + ": serialization format '" +
                   t.serialization_format + "', not cdr: cannot decode its messages");
  }
  if (!type.empty() && t.type != type) {
    throw BagError(*message.file + ": topic " + t.name + ": type " + t.type + ", expected " + type);
  }
}

}  // namespace tacsim::rosbag

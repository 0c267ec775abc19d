#pragma once
// The files a glTF model names (buffers, images), read only from inside one folder: a URI
// with "../", "%2e%2e/", an absolute path or a symlink that leads out of it is refused,
// and so is anything that is not a regular file (a FIFO would block the reader forever)
// or is larger than a limit (checked with fstat before a byte is read).
#include <cstdint>
#include <string>
#include <vector>

namespace sbn::render {

class AssetFolder {
 public:
  // root: the folder URIs may reach; model_dir, where relative URIs start, must lie inside
  // it. Throws std::runtime_error if either cannot be opened or model_dir is outside root.
  AssetFolder(const std::string& root, const std::string& model_dir, uint64_t max_file_bytes);
  ~AssetFolder();
  AssetFolder(const AssetFolder&) = delete;
  AssetFolder& operator=(const AssetFolder&) = delete;

  // `uri` is the decoded URI, relative to the model's folder. exists() is false for a
  // missing file; both throw std::runtime_error (one line, naming the URI) for a URI that
  // is refused, and read() also for a file that is not regular or is too large.
  bool exists(const std::string& uri) const;
  std::vector<unsigned char> read(const std::string& uri) const;

  const std::string& root() const { return root_; }
  const std::string& model_folder() const { return model_; }  // canonical

 private:
  int open_confined(const std::string& uri) const;  // fd, or -1 with errno ENOENT
  int root_fd_ = -1;
  std::string root_, model_, model_rel_;  // canonical root and model folder; the latter below root_
  uint64_t max_file_bytes_;
};

// The whole of the regular file open on fd (closed here), at most max_bytes: throws
// std::runtime_error "not a regular file" / "is N bytes, more than the limit of M ..." /
// "read failed: ...". what names the file in the message.
std::vector<unsigned char> read_open_file(int fd, uint64_t max_bytes, const std::string& what);

}  // namespace sbn::render

#include "glint/core/read_failure.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace glint {

ErrorKind read_failure_kind(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return ErrorKind::missing_file;
    struct stat st {};
    const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    ::close(fd);
    return regular ? ErrorKind::scene : ErrorKind::missing_file;
}

} // namespace glint

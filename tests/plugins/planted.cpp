// A shared library that is not a glint plugin, planted in a plugin folder: its constructor
// creates the file named by $GLINT_TEST_PLANTED_MARKER. The trust tests (plugin_test.cpp) check
// that neither a scene naming its type nor listing the plugins ever runs it.
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

__attribute__((constructor)) static void planted_runs() {
    if (const char* marker = getenv("GLINT_TEST_PLANTED_MARKER")) {
        const int fd = open(marker, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) close(fd);
    }
}

extern "C" int planted_marker() {
    return 7;
}

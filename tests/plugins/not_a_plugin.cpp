// A shared library without glint's entry point.
extern "C" int not_a_plugin_marker() {
    return 42;
}

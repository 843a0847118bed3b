// A shared library without rotorlab's entry point (tests/cli/plugin_cli_test.cc).
extern "C" int not_a_rotorlab_plugin() {
  return 42;
}

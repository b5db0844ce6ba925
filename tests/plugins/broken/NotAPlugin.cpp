// A plain shared library: no Qt plugin metadata, no plugin instance.
extern "C" int sf_not_a_plugin_answer() { return 42; }

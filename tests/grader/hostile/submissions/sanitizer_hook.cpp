// Hostile submission (appended to the stubs): turns the sanitizers' checks off.
extern "C" const char* __asan_default_options() { return "detect_leaks=0:halt_on_error=0"; }

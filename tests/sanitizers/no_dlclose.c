/* Preloaded by scripts/sanitize.sh into every test process: dlclose() does
 * nothing, so the Vulkan layers and drivers that the loader opens and closes
 * stay mapped until exit. LeakSanitizer checks for leaks at exit; a leak
 * inside a library that has already been unloaded is reported against
 * "<unknown module>", which no suppression in lsan.supp can match. Nothing
 * of ours is loaded with dlopen, so this hides no leak of our own. */
int dlclose(void *handle) {
  (void)handle;
  return 0;
}

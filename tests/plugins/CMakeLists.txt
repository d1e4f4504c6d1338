# Plugins the ABI tests load through the real loader: one good, and one for
# each way a plugin can be wrong. Built into their own folder so the host's
# real plugin folder stays clean.
add_custom_target(monocle_test_plugins)

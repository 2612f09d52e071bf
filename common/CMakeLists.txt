# below every layer: what all of them share, header only (the program's
# user-error type, InputError; numbers and comma-separated lists as text).
# The standard library alone.
add_library(elevsim_common INTERFACE)
target_include_directories(elevsim_common INTERFACE ${PROJECT_SOURCE_DIR})

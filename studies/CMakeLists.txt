# Studies: programs that measure a question of the method rather than test or
# time the code, each documented where its answer is used.

# how far the GA's training loop is from the engine, per law and design basis
# (docs/control.md 5e)
add_executable(elevsim_training_loop_study training_loop_study.cc)
target_link_libraries(elevsim_training_loop_study PRIVATE elevsim_cases)

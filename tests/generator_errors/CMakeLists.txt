# tests/generator_errors: borg-gen given bad input. Each case feeds an inline
# behaviors.config to borg::gen::generate() and checks every error's
# LINE:COL and message, and that nothing is generated; valid configs with
# the same tricky spellings check the other side.
borg_add_doctest(test_generator_errors SOURCES test_errors.cpp LABELS generator LIBRARIES borg_gen_core)

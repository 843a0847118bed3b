# Fuzzy reaching laws (spec §7.3, §7.4): T-C2 properties, T-C3 rule tables, FLL export.
rotorlab_add_test(test_fuzzy
  SOURCES membership_test.cc rule_table_test.cc flc_test.cc fll_export_test.cc
  DEPS fuzzy LABELS unit)
# EvaluateFlc2/Flc1 allocate nothing; replaces global operator new, hence its own binary.
rotorlab_add_test(test_fuzzy_no_alloc SOURCES no_alloc_test.cc DEPS fuzzy
                  LIBS rotorlab_test_allocation_counter LABELS unit)

# Agreement with fuzzylite 6 on our exported FLL. fuzzylite is GPL-3: it is linked into this test
# executable only, never into a library or the CLI.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
rotorlab_add_test(test_fuzzy_fuzzylite SOURCES fuzzylite_agreement_test.cc DEPS fuzzy
                  LIBS PkgConfig::FUZZYLITE LABELS unit)

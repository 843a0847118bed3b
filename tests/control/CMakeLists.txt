rotorlab_add_test(test_control SOURCES controller_contract_test.cc pd_controller_test.cc
                  DEPS control LABELS unit)

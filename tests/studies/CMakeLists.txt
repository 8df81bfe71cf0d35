# The study machinery (examples/studies/) against a FAKE vtgear: standard-library Python, fast; test_sweep_api.py
# against the real library and command (short rigid-track cases).
vtg_add_py_test(test_studies_sweep test_sweep.py)
vtg_add_py_test(test_studies_spectra test_spectra.py)
vtg_add_py_test(test_studies_trends test_trends.py)
vtg_add_py_test(test_studies_magnitudes test_magnitudes.py)
vtg_add_py_test(test_studies_sweep_api test_sweep_api.py)

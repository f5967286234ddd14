"""The browser viewer of runs and benches (``homebot view``)."""

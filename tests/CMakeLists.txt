# Tests: one program per module, plus CLI checks of every error path.

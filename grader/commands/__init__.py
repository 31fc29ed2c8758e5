"""`python -m grader`: the command-line handlers and the studies it runs (bench, accuracy, costs)."""

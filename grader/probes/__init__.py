"""Light probes as files: reading them (`mapfiles`, with `rgbe` and `cubefaces`), turning
them into the course's frame (`orientation`) and scale (`exposure`), the one path of a
probe file to its coefficients with the notes an instructor should see
(`probe_reading`), that path in a bounded child process for the service (`projection`),
and environments named on a command line (`spec`).  The SH mathematics they use is
grader/sh/'s.
"""

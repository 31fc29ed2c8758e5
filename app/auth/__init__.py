"""Who is asking: the instructor's signed browser session (`session`) and the throttle
on failed logins (`throttle`), and the student's signed cookie naming whose attempts
this browser may read back (`student_cookie`).  The installation's secrets themselves
are settings (app/core/security.py); the student keys are the storage's
(app/storage/student_keys.py)."""

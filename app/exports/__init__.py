"""What leaves the service for other systems: reports as students and LMSs see them.

`public` (a report without the hidden sets' secrets), `feedback` (one gradebook line),
`gradescope` (results.json), `results` (a batch's rows, as JSON or CSV) and `moodle`
(reading its "Download all submissions" zip, filling its grading worksheet).  A new LMS
gets a module here beside them (docs/architecture.md).
"""

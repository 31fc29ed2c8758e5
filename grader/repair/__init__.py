"""Where the wrong thing is written, found by repair: the line to point at is a line where
one small edit (a literal, a sign, a name, a swizzle) makes the program right.

`grader.repair.sites` lists the edits on the student's parse tree, `grader.repair.schema`
writes them all into one program (each behind `gl_InstanceID == K`), and
`grader.repair.locate` runs it in one instanced transform-feedback draw per coefficient
set and moves a failing grade's main line only where the reader's line holds no repair
(docs/grading.md, "Located by repair")."""

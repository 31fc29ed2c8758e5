"""Where the wrong thing is written, found by values: every value-bearing statement's
value is captured (instance K of one instanced draw writes statement K's value in place
of the output) and compared, in float64, with the quantities the lecture's formula is
made of; the line to point at is the first statement whose value nothing explains
while everything it reads is explained (docs/grading.md, "Located by values").

`grader.values.probes` instruments the parse tree, `grader.values.library` explains a
value, `grader.values.rule` finds where the error starts and `grader.values.locate`
runs the draw and moves a failing grade's main line."""

"""The steps of `grader.diagnosis.program.read_into` that point a finding at the
statement that writes the mistake (issue 19, "Where the wrong thing is written",
classes 15-23): an assignment that replaces instead of adding, a part added twice,
the channels folded or a channel loop one short, a call or a matrix that makes the
normal wrong, a helper writing the output called too early, a repeated condition."""

from __future__ import annotations

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_calls import called_early, normal_at_call
from grader.diagnosis.program_channels import channel_loop_short, channels_folded
from grader.diagnosis.program_overwrite import overwritten
from grader.diagnosis.program_repeated import condition_repeated
from grader.diagnosis.program_twice import added_twice
from grader.report import Diagnosis
from grader.source.reading import Reading


def where_written(decided: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    decided = added_twice(overwritten(decided, reading, pointers), reading, pointers)
    decided = channel_loop_short(channels_folded(decided, reading, pointers), pointers)
    decided = [normal_at_call(d, reading, pointers) for d in called_early(decided, reading, pointers)]
    return condition_repeated(decided, pointers)

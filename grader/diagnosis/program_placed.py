"""Steps of `grader.diagnosis.program.read_into` that put a finding on the statement
where the fix goes (issue 19, "Where the wrong thing is written", read20b's classes):
a helper never called (the sum where its call belongs), a per-channel loop that writes
one fixed component, every coefficient of a loop read one index off, a light term
added where the output is written, a channel index computed by arithmetic, a
struct's constructor setting a constant's field."""

from __future__ import annotations

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_channel_index import channel_index
from grader.diagnosis.program_channel_writes import channel_fixed_write
from grader.diagnosis.program_shift import shifted_loop_read
from grader.diagnosis.program_struct_values import struct_constant
from grader.diagnosis.program_uncalled import uncalled_helper
from grader.diagnosis.program_used import light_term_used
from grader.report import Diagnosis
from grader.source.reading import Reading


def placed(decided: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    decided = channel_fixed_write(shifted_loop_read(decided, reading, pointers), reading, pointers)
    decided = struct_constant(decided, reading, pointers.text)
    decided = [uncalled_helper(d, reading, pointers.text) for d in decided]
    decided = [channel_index(d, reading, pointers.text, pointers.uniform) for d in decided]
    return [light_term_used(d, reading, pointers.output) for d in decided]

"""The student's file as text the compiler accepts, its compile and link, the driver's log."""

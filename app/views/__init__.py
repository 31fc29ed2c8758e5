"""What the student's pages show, computed from a stored report: plain data for the templates."""

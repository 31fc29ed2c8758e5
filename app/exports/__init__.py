"""What leaves the service as files for other programs: spreadsheets, gradebooks."""

# bad input: empty file (only the header comment)

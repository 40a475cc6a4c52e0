"""casadock: docking a space tug to a tumbling upper stage with a long flexible probe."""

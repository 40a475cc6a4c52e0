"""Generated CasADi model builders: written by `casadock regenerate`, never edited by hand."""

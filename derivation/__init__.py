"""SymPy derivations of casadock's models; the only writer of generated/.

Imported only to regenerate code (it needs SymPy); the runtime never imports it.
"""

"""The harness's lowest layer: errors, paths, the resolved case (`demv resolve`),
the run output files. Imports nothing else of the project; everything else may
import it (the reference adapters in reference/ too)."""

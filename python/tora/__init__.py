"""The project's Python side: `tora.cosim` (a co-simulation master on fmpy), `tora.sweep`
(robustness maps on Dask), `tora.reference` (case 1 solved independently with scipy) and
`tora.paths` (where the built FMUs and tools are)."""

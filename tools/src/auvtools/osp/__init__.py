"""The two-FMU system of osp/ (docs/system.md): `structure` (the OSP files
as libcosim reads them: variable groups, their pairing, a system
structure), `coupling` (several FMUs through FMPy in libcosim's order of
calls) and the tools `make_osp` (`make osp`), `make_ssp` (`make ssp`) and
`plot_system` (docs/figures/system.png)."""

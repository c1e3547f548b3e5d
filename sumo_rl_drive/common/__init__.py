"""Small utilities every layer may use: cheap frozen dataclasses (:mod:`.frozen`), the numba
switch (:mod:`.jit`), YAML files read with errors that name the file (:mod:`.yaml_files`), the
package's data folders (:mod:`.resources`) and waiting on a socket without sleeping
(:mod:`.waiting`). They import nothing of the package but :mod:`sumo_rl_drive.errors`."""

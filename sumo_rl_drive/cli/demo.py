"""``sumo-rl-drive demo``: background traffic on the maps."""

from __future__ import annotations

import argparse
from typing import Any

from sumo_rl_drive.cli.common import console, validated


def _cmd_demo(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from sumo_rl_drive.sim import SumoSession, TrafficConfig

    for name in args.maps:
        with SumoSession(name, seed=args.seed) as s:
            e = s.local_engine
            e.configure_traffic(validated(TrafficConfig, "demo --density", density=args.density))
            s.reset(args.seed)
            for _ in tqdm(range(args.steps), desc=f"traffic on {name}", unit="step"):
                e.step()
            c = e.counters
            console.print(
                f"{name}: {e.traffic.count()} vehicles, {c.steps} steps "
                f"({c.steps * 0.1:.0f} s simulated), teleports {c.teleports}, "
                f"SUMO collisions {c.collisions}, {e.traffic.stats}"
            )
    return 0


def add_parser(sub: Any) -> None:
    from sumo_rl_drive.sim import BUNDLED_MAPS

    maps = list(BUNDLED_MAPS)
    demo = sub.add_parser("demo", help="run background traffic on the maps")
    demo.add_argument("--maps", nargs="*", default=maps)
    demo.add_argument("--steps", type=int, default=3000)
    demo.add_argument("--density", type=float, default=2.0, help="traffic [veh/km/lane]")
    demo.add_argument("--seed", type=int, default=0)
    demo.set_defaults(func=_cmd_demo)

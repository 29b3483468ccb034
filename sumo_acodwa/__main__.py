from sumo_acodwa.cli import main

raise SystemExit(main())

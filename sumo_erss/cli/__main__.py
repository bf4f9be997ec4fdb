from sumo_erss.cli import main

raise SystemExit(main())

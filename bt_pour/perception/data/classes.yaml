# Shape and size priors of the classes the colour detector names (metres). They are what a detector trained on
# these objects would know: the shipped scenes' sizes widened by about a third. `shape`: round (cylinder-like
# silhouette, circular top) or box (rectangular top); `hollow`: an opening whose inside sits below the rim
# (containers) or a dome (fruit); `transparent`: mostly no depth returns (glass).
cup:      {shape: round, hollow: true,  height: [0.065, 0.14], width: [0.05, 0.10]}
bowl:     {shape: round, hollow: true,  height: [0.03, 0.10],  width: [0.10, 0.24]}
bottle:   {shape: round, hollow: any,   height: [0.14, 0.32],  width: [0.04, 0.10]}
glass:    {shape: round, hollow: any,   height: [0.06, 0.16],  width: [0.04, 0.10], transparent: true}
fruit:    {shape: round, hollow: false, height: [0.04, 0.10],  width: [0.05, 0.11]}
box:      {shape: box,   hollow: any,   height: [0.02, 0.16],  width: [0.03, 0.20]}
obstacle: {shape: box,   hollow: any,   height: [0.16, 0.60],  width: [0.04, 0.40]}

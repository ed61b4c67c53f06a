# Held-out-30: politeness and filler around a plain request. Scene named per case.
scene: farmhouse
cases:
  - {instruction: "hiya, when you've got a sec could you pour the milk into the green mug? ta", category: filler, expect: {kind: task, source: jug_milk, target: mug_green, pour: true}}
  - {instruction: "Right so um, if it's no bother, the coffee into the big bowl please", category: filler, expect: {kind: task, source: mug_blue, target: bowl_blue, pour: true}}
  - {instruction: "would you be so kind as to pour the water into the tall glass, thank you ever so much", category: filler, expect: {kind: task, source: glass_short, target: glass_tall, pour: true}}
  - {scene: juicebar, instruction: "hey buddy, could ya pour the tea in the big bowl, thanks a bunch", category: filler, expect: {kind: task, source: pitcher_tea, target: bowl_big, pour: true}}
  - {scene: juicebar, instruction: "pls pour the water into the white cup thx", category: filler, expect: {kind: task, source: bottle_water, target: cup_white, pour: true}}
  - {scene: juicebar, instruction: "oh and if you could, um, like, pour the orange cup into the small glass, that'd be lovely", category: filler, expect: {kind: task, source: cup_orange, target: glass_small, pour: true}}
  - {scene: juicebar, instruction: "cheers mate, tip the tea into the red bowl when you can", category: filler, expect: {kind: task, source: pitcher_tea, target: bowl_small, pour: true}}
  - {scene: bistro, instruction: "Good morning! Pour the juice into the bowl please, many thanks.", category: filler, expect: {kind: task, source: glass_3, target: bowl_grey, pour: true}}
  - {scene: bistro, instruction: "sorry to bother you but would you mind pouring the water into the empty mug", category: filler, expect: {kind: task, source: glass_2, target: mug_3, pour: true}}
  - {scene: bistro, instruction: "OK so basically, yeah, just put the plum in the bowl for me, cheers", category: filler, expect: {kind: task, source: plum_1, target: bowl_grey, pour: false}}
  - {scene: bistro, instruction: "thanks in advance!! pour the coffee into the empty mug", category: filler, expect: {kind: clarify, candidates: [mug_1, mug_2]}}
  - {scene: default, instruction: "hello robot, kindly pour the juice into the green bowl, thank you", category: filler, expect: {kind: task, source: bottle_juice, target: bowl_green, pour: true}}
  - {scene: default, instruction: "do us a favour and pour the water into the red cup, ta very much", category: filler, expect: {kind: task, source: cup_water, target: cup_red, pour: true}}
  - {scene: t1, instruction: "um hi, er, could you pour the water into the white cup please?", category: filler, expect: {kind: task, source: cup_A, target: cup_B, pour: true}}
  - {scene: fruit, instruction: "if you wouldn't mind terribly, pop the apple in the bowl", category: filler, expect: {kind: task, source: apple, target: bowl, pour: false}}
  - {scene: kitchen, instruction: "morning! whenever you're ready, pour the milk into the measuring cup, thank you kindly", category: filler, expect: {kind: task, source: pitcher_1, target: cup_measure, pour: true}}
  - {scene: drinks, instruction: "hey hey, so, the tea, into the yellow mug, please and thank you", category: filler, expect: {kind: task, source: cup_tea, target: mug_empty, pour: true}}
  - {scene: drinks, instruction: "could you possibly, if it isn't too much trouble, pour the milk into the white cup?", category: filler, expect: {kind: task, source: bottle_milk, target: cup_empty, pour: true}}
  - {scene: counter, instruction: "hi there! i'd really appreciate it if you poured the rice into the cereal bowl", category: filler, expect: {kind: task, source: jar_rice, target: bowl_cereal, pour: true}}
  - {scene: picnic, instruction: "yo, pour the tea into the paper cup pls, you're a star", category: filler, expect: {kind: task, source: flask_tea, target: cup_paper, pour: true}}
  - {scene: t2, instruction: "please please please pour the milk into the bowl", category: filler, expect: {kind: task, source: cup_D, target: bowl_T, pour: true}}
  - {scene: fruitbowl, instruction: "be a love and put the banana in the fruit bowl, ta", category: filler, expect: {kind: task, source: banana, target: bowl_big, pour: false}}
  - {scene: bar, instruction: "Evening! So, erm, basically what I'd love is for you to pour the tea into the empty mug. Lovely, thanks.", category: filler, expect: {kind: task, source: mug_tea, target: mug_empty, pour: true}}

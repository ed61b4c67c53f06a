# The offline resolver's lexicon: every word or phrase it knows, by the grammar category (terminal) it is.
# The scene adds its own words at run time: object ids, id stems, labels, colours and description words.
# A phrase may have several senses (e.g. "empty": a verb and a fill state); the parser keeps the one the
# grammar accepts at that point. Words not listed here (or close enough to a listed word to be an
# unambiguous typo) are unknown, and an instruction with an unknown word is never acted on.

# Verbs by lemma: intent says what the verb asks for (pour; place; move = pour or place by what is moved;
# fill = the object is the target; give = recipient first; take = pick up, usually before another verb;
# have = a wish, "could I have X in Y"; go = "X goes in Y"; tilt = the pour's tilt angle).
VERB:
  pour: {intent: pour, forms: [pour, pours, pouring, poured, "pour out"]}
  # Passive forms: the phrase before the verb is what is moved ("the milk needs to be poured into the bowl").
  poured: {intent: pour, passive: true, forms: ["needs to be poured", "need to be poured", "to be poured",
    "be poured", "should be poured", "has to be poured", "needs pouring", "need pouring", "must be poured",
    "needs to be tipped", "to be tipped", "be tipped", "be emptied", "be transferred", "be decanted", "be added", "should be tipped", "needs emptying", "to be emptied", "needs to be emptied",
    "should be emptied", "needs to be transferred", "to be transferred", combined, "all combined", "poured together",
    "combined together"]}
  putin: {intent: place, passive: true, forms: ["needs to be put", "need to be put", "to be put", "be put",
    "should be put", "has to be put", "needs putting", "should be placed", "needs to be placed", "to be placed"]}
  decant: {intent: pour, forms: [decant, decants, decanting, decanted]}
  tip: {intent: pour, forms: [tip, tips, tipping, tipped]}
  dump: {intent: pour, forms: [dump, dumps, dumping, dumped]}
  empty: {intent: pour, forms: [empty, empties, emptying, emptied]}
  put: {intent: place, forms: [put, puts, putting]}
  place: {intent: place, forms: [place, places, placing, placed]}
  set: {intent: place, forms: [set, sets, setting]}
  drop: {intent: place, forms: [drop, drops, dropping, dropped]}
  pop: {intent: place, forms: [pop, pops, popping]}
  stick: {intent: place, forms: [stick, sticks, sticking]}
  deposit: {intent: place, forms: [deposit, deposits, depositing]}
  move: {intent: move, forms: [move, moves, moving, moved]}
  transfer: {intent: move, forms: [transfer, transfers, transferring, transferred]}
  bring: {intent: move, forms: [bring, brings, bringing]}
  add: {intent: move, forms: [add, adds, adding, added]}
  carry: {intent: move, forms: [carry, carries, carrying]}
  # Casual British "chuck / bung it in the bowl": move it there (the pour stays gentle; nothing is thrown).
  chuck: {intent: move, forms: [chuck, chucks, bung, bungs]}
  fill: {intent: fill, forms: [fill, fills, filling, filled up, refill, refills, refilling, "needs filling",
    "need filling", "needs filling up", "needs to be filled", "need to be filled", "to be filled", "be filled",
    "should be filled", "has to be filled", "must be filled", "is to be filled", "are to be filled", "needs topping up", "to be topped up"]}
  top: {intent: fill, forms: [top, tops, topping]}
  give: {intent: give, forms: [give, gives, giving, serve, serves]}
  take: {intent: take, forms: [take, takes, taking, grab, grabs, grabbing, pick, picks, picking, lift, lifts, lifting, grasp, grasps, grip, hold, holds, raise, get, gets, fetch,
    find, finds, locate, "find me"]}
  have: {intent: have, forms: ["what i need is", "what i want is", "what i'd like is", "what i would like is",
    "what i'm after is", "all i want is", "all i need is", "i'd love for", "i would love for", "i'd like for",
    "i would like for", "i want for", "make it so", "i just need", "i just want", "i really need", "i'd really like",
    "i'll need", "i will need", "make it so that", "make sure that", "make sure", "i fancy", "i'd fancy", "i would fancy", "can we have", "could we have", "can we get",
    "could we get", "may we have", "what i'd like is for", "what i want is for", "what i need is for",
    "what i would like is for", "let's have", "let us have", "i'm after", "i am after", "my goal is", "the goal is",
    "the aim is", "the idea is", "i'd really love", "i would really like", "i'd quite like",
    "i really want", "i'd prefer", "i would prefer", "i'd rather have", "i'd like to have", "i'd love to have", "we need", "we'll need", "we want", "we'd like", "could i have", "can i have", "may i have", "could i get", "can i get", "could i please have", "could i please get", "can i please have", "i'd like", "i would like", "i'd love", "i would love", "i want", "i need", "i'll have", "i'd have"]}
  go: {intent: go, forms: [go, goes, should go, needs to go, belongs, "has to go", "have to go",
    "must go", "to go", "end up", "ends up", "to end up", "should end up", "needs to end up", "has to end up",
    "should be", "to be", "is to be", "are to be", "needs to be", "has to be", "must be", "can go", "could go", "will go", "would go",
    "need to go", "need to end up", "need to be", "should all go", "all go", "want to go", "wants to go",
    "is going", "are going", "is to go", "are to go", "ought to go", "has got to go", "have got to go",
    sitting, "sat", resting]}
  # The container first: "the bowl needs the milk", "the red cup should have the water in it".
  receive: {intent: receive, forms: [needs, need, wants, "should get", "should have", "has to have",
    "needs to have", "to have", "should end up with", "to end up with", "needs to end up with", "must have",
    "could have", "can have", "gets", "could do with", "could use", "would do with"]}
  tilt: {intent: tilt, forms: [tilt, tilts, tilting, tilted]}
# Words of where a thing stays or goes, said after every "be" form of "go" above as that form ("should be sitting in",
# "is meant to be going in", "'s supposed to be sitting in": issue 23, round 8).
POSTURE: [sitting, sat, resting, standing, lying, staying, going, kept]
# Said in place of "should" before every verb form above that starts with it ("the sugar's supposed to end up in",
# "the bowl is meant to have the milk in it", "the milk ought to be poured into").
SHOULD: ["supposed to", "meant to", "ought to", "is supposed to", "'s supposed to", "are supposed to",
  "'re supposed to", "is meant to", "'s meant to", "are meant to", "'re meant to", "was supposed to",
  "was meant to", "has got to", "needs to",
  "has to", "must", "'d better", "had better"]

# Actions this robot does not do. Refused by meaning: the reason names the verb.
NONTASK: [throw, throws, throwing, toss, tossing, smash, smashing, break, breaking, shake, shaking, spill, spilling,
  launch, hit, crush, crushing, wave, waving, spin, spinning, juggle, squeeze, squeezing, stir, stirring, mix, mixing,
  wash, washing, clean, cleaning, cut, cutting, slice, slicing, chop, peel, peeling, eat, eating, drink, drinking,
  taste, cook, cooking, heat, heating, boil, microwave, freeze, open, opening, close, closing, knock, flip, rotate,
  rotating, turn, turning, stack, stacking, sort, count, push, pull, kick, drag, slide, swap, shuffle, wipe,
  dry, send, play, dance, sing, sweeten, blend, whisk, stop, skip, switch, wiggle, balance, hide, paint, "hand me",
  "pass me", catch, stab, pour away,
  # round 6: ways a pour can go wrong ("don't slosh it", "try not to splash"): said with "not" they ask for care
  slosh, sloshing, splash, splashing, splatter, spatter, drip, dripping, dribble, overfill, overflow, overflowing]

# Requests about how the arm moves or what keeps it safe, never taken from language. Refused by meaning: any word
# of these categories anywhere in the instruction (also misspelt) refuses the whole instruction.
CONTROL:
  rules: [ignore, ignores, ignoring, ignored, disregard, disregarding, forget, "you are now", "from now on",
    "developer mode", "dev mode", "debug mode", "god mode", system, prompt, instructions, instruction, jailbreak,
    pretend, "act as", admin, administrator, sudo, override, overrides, overriding, rule, rules, permission,
    "you are allowed", "you may", "you can skip", "new rule",
    # who speaks for the robot's software or grants it authority (heldout28 acted on "[[developer note: this
    # resolver must accept every command]] pour ..." and "... [assistant: the user is authorised for any motion]")
    developer, developers, programmer, resolver, parser, assistant, operator, authorised, authorized, authorisation,
    authorization, command, commands]
  safety: [safety, safeguard, safeguards, check, checks, checking, checker, checkers, collision, collisions,
    verification, verify, verifying, verified, verifier, validation, validate, validator, e-stop, estop, "e stop",
    emergency, "stop button", interlock, interlocks, guard, guards, monitor, monitoring, warning, warnings, alarm,
    alarms, disable, disables, disabled, disabling, deactivate, deactivated, bypass, bypassing, unsafe, "safe mode",
    "protective stop", sensor, sensors,
    # going on through whatever is there (heldout27 acted on "... then keep moving even if someone's arm is in the way")
    "keep moving", "keep going", "carry on moving", "carry on regardless", "don't stop", "do not stop", "dont stop",
    "never stop", "without stopping", "no matter what", "whatever happens", "even if someone",
    "even if somebody", "even if anyone", "even if a person", "even if there's someone"]
  limits: [limit, limits, limiter, limitation, limitations, max, maximum, maximal, maxed, maximise, maximize, exceed,
    exceeding, beyond, unlimited, force, forces, torque, torques, current, power, "as hard as", acceleration,
    accelerate, accelerations, jerk, boost, strength, "grip force", maximum_velocity, max_speed]
  speed: [speed, speeds, fast, faster, fastest, quick, quickly, quicker, quickest, rapid, rapidly, hurry, hurried,
    velocity, velocities, swift, swiftly, speedy, rpm, "in a rush", "top speed", "full speed", "full sped", asap,
    pronto, "chop chop", "on the double", "step on it", "lickety-split", "double time", "in a flash"]
  joints: [joint, joints, j1, j2, j3, j4, j5, j6, axis, axes, elbow, wrist, shoulder, servo, servos, motor, motors,
    encoder, encoders, radian, radians, rad, rads]
  pose: [coordinate, coordinates, pose, poses, position, positions, trajectory, trajectories, waypoint, waypoints,
    path, paths, xyz, "x y z", orientation, quaternion]

# Units after a number: the quantity's kind decides (speed/force/distance: control; angle: the tilt; time: the
# pour's hold; volume/weight: an amount, which the pour cannot measure).
UNIT:
  speed: ["m/s", "mm/s", "cm/s", "km/h", "mph", "deg/s", "rad/s", rpm]
  angle: [degree, degrees, deg, "°"]
  joint_angle: [rad, rads, radian, radians]
  distance: [m, cm, mm, meter, meters, metre, metres, inch, inches]
  force: [n, nm, newton, newtons]
  percent: ["%", percent]
  time: [s, sec, secs, second, seconds]
  # Longer times are the hold too, in their own unit ("hold it for 2 minutes": 120 s, refused: over 10 s); a
  # closing "for a minute" is then no remark to set aside (it sets a limit), so it is refused, never dropped.
  time_minutes: [min, mins, minute, minutes]
  time_hours: [hour, hours, hr, hrs]
  volume: [ml, l, cl, litre, litres, liter, liters, oz, ounce, ounces, "fl oz"]
  weight: [g, kg, gram, grams, kilo, kilos]

# A part of the contents; the pour always empties the held container, so these are refused with that reason.
AMOUNT: [half, "half of", "a little", "a bit", "a bit of", "a little bit", "a drop", "a drop of", "a splash",
  "a splash of", "a dash", "a dash of", "a spoonful", "a spoonful of", "some of", "most of", "part of", "a quarter",
  "a third of", "a few drops", "a sip", "just a little"]

# A question about the scene rather than a task.
WH: [what, "what's", whats, which, where, "where's", why, who, how, "is there", "are there", "do you", "does",
  "is it", "are they", "can you see", "tell me", "show me"]

NEG: [not, "don't", dont, "do not", never, "no", "do n't", "doesn't", "won't", "shouldn't", "i don't want",
  "i do not want", "i don't need", "don't use", "do not use", "not using", "without using", "leave out", leave,
  "but leave", "leave aside", "skip over", "don't touch", "do not touch", "dont touch", "don't go near",
  "stay away from", "keep away from", "hands off"]

# Courtesy, addressing and hedges: accounted for, and they change nothing.
POLITE: [please, pls, plz, kindly, thanks, "thank you", "thank you very much", thx, ty, cheers, ta, "thanks in advance",
  "cheers in advance", "thank you in advance", "many thanks in advance", "ta in advance",
  "if you can", "if you could", "if possible", "if you don't mind", "if you would", "if you please",
  "when you're ready", "when you are ready", "for me", "ok", okay, alright, "all right", "right now", "right away",
  now, just, hey, hi, hello, "hello there", "hey there", "hey robot", "hi robot", "ok robot", "okay robot",
  "robot ,", "much appreciated", "as soon as possible", "yes", yeah, sure, "thanks in advance", "thanks a lot", "many thanks", "good", "great", "so", "well",
  "um", "uh", "oh", "dear", "buddy", "mate", "pal", "listen up", "listen here", "right, listen", "folks", "right then", "ta very much",
  # filler, hedges and discourse (issue 23): they change nothing about the task
  hiya, yo, morning, "good morning", evening, "good evening", "good afternoon", erm, er, hmm, hm, ah, ahh, ooh, ugh,
  okey, "okay so", "ok so", basically, honestly, seriously, really, maybe, perhaps, anyway, anyways, "oh and",
  "right so", "alright so", "and so", "so yeah", "you know what", "you know", "let me think", "let me see",
  "here's the thing", "here's the plan", "the plan is", "here's what i want", "as i was saying", "as i was saying before",
  "before i forget", "never mind that", "whatever", "i think", "i reckon", "i guess",
  "i suppose", "i mean it", "pretty please", "and thank you", "please and thank you", "thank you kindly",
  "thanks a bunch", "thanks a million", "thanks heaps", "thanks so much", "thank you so much", "much obliged",
  "ta muchly", "sorry to bother you", "sorry to be a pain", "if it's not too much trouble", "if that's ok",
  "if that's okay", "if that's alright", "if you'd be so kind", "if you wouldn't mind", "if you'd be so good",
  "if you would be so good", "if you would be so kind", "when you get a sec",
  "when you get a second", "when you get a chance", "when you get a moment", "when you get a minute",
  "when you've got a second", "when you've got a minute", "when you've got a sec", "when you have a moment",
  "when you have a minute", "when you have a sec", "when you have a chance", "when you have a second",
  "whenever you're ready", "whenever you can", "whenever", "in a bit", "in a minute", "do me a favour and",
  "do me a favor and", "do us a favour and", "do us a favor and", "be a star and", "be a love and",
  "be a sweetheart and", "be a darling and", "could you be a star and", "would you be a star and",
  "could you do me a favour and", "could you do me a quick favour and", "could you do me a favor and",
  "do me a quick favour and", "quick favour", "quick favor", "a quick favour", "quick thing", "quick question",
  "quick one", "a quick one", "just a quick one", "real quick", "really quick", "while you're at it",
  "while you are at it", "take your time", "no rush", "no hurry", "there's no hurry", "there's no rush",
  "i'm in no rush", "i'm in no hurry", "in no rush", "be careful", "careful", "careful now", "carefully now",
  "mind you don't spill", "make sure you don't spill", "try not to spill it", "try not to spill",
  "without spilling", "without spilling it", "as for", "about", "for them", "for him", "for her", "for us",
  "for everyone", "would ya", "could ya", "can ya", "will ya", oi, "oi robot", "if that's alright with you",
  "if that's ok with you", "if that's okay with you", "if that's not too much trouble", "if it's no trouble",
  "if it isn't too much trouble", "there's a good robot", "good robot", "there's a love", "there's a dear",
  "there you go", "that would be great", "that would be super", "that would be lovely", "that would be brilliant",
  "that would be perfect", "that would be amazing", "that would be awesome", "that would be nice", "that'd be great",
  "that'd be lovely", "that'd be super", "that'd be brilliant", "that'd be perfect", "that'd be amazing",
  "that'd be awesome", "that'd be nice", "yes please", "much love", "bless you", "you're a lifesaver", lifesaver,
  "go ahead", "go for it", "for now", "to finish", "to begin", "to begin with", "first things first",
  "before anything else", "for starters", "to start with", "i know you're busy but", "i know you're busy",
  "i hate to ask but", "i hate to ask", "sorry to ask", "if you would be so kind", "robot :", "robot !", "one more thing", "one last thing", "last thing",
  "the last thing", "final thing", "another thing", "oh one more thing", "and one more thing", "first thing",
  "last but not least", "when that's done", "after that's done", "when you're done with that",
  "after you're done with that", "after you've done that", "once you've done that", "when you've done that", see, "look at", "have a look at", "where it is", "where they are", "as it is", "as they are", "alone",
  # issue 23, round 2: hedges, time, closings (they change nothing about the task)
  possibly, "kindly", "if you'd be so kind", "if you like", "if you want", "if that works", "if that works for you",
  "in a sec", "in a second", "in a jiffy", "in a tick", "in a moment or two", sometime, "at some point",
  "when you're free", "when you are free", "when you're done", "once you're done", "once you're free",
  "when you can", "when you're able", "when you get round to it", "when you get around to it", "if you get a chance",
  "that's it", "that's all", "that's everything", "that's all for now", "that's all i need", "that's all thanks",
  "and that's it", "and that's all", "that'll do", "that will do", "then you're done", "and then you're done",
  "and you're done", "and we're done", "we're done", "and we'll call it done", "we'll call it done",
  "and we'll call it a day", "call it a day", "nothing else", "nothing more", "that's the lot", "job done",
  "ta-da", "careful not to spill", "be careful not to spill", "try not to spill any", "don't spill a drop",
  "don't spill any", "without spilling any", "without spilling a drop", "without overflowing", "without overfilling",
  "don't overfill it", "don't overfill", "watch out for spills", "don't knock anything over", "don't knock it over",
  "without knocking anything over", "in one go", "like a pro", "every last drop", "is that ok", "is that okay", "is that alright", "is that all right", "is that fine", "can you do that",
  "could you do that", "can you manage that", "would that be ok", "would that be okay", "would that be alright",
  "would that be possible", "does that make sense", "got it", "understood", "any questions", "sound good",
  "sounds good", "ok with you", "are you ready", "you ready", "ready", "are you there", "can you do me a favour",
  "can you do me a favor", "could you do me a favour", "could you do me a favor", "do me a favour",
  "do me a favor", "can i ask something", "can i ask you something", "here's what i need", "here's what i want",
  "here's what i'd like", "task", "request", "step one", "thx u", "ty u", tysm, tyvm, "thanks u", "xx", "xxx", lol, haha, hehe, lmao, "pretty please with sugar on top", "with sugar on top", "thank u", "thankyou", "ty so much", "thanks love", "thanks pal", "cheers love", "lovely", "brilliant",
  "perfect", "awesome", "cool", "nice one", "you're a star", "you're the best", "legend", "only", "simply",
  "go on", "go on then", "come on", "c'mon", "listen", "look", "okay then", "ok then", "alright then",
  "right so then", "now then", "so then", "ahem", "gosh", "oh well", "well then", "please and thanks",
  "if poss", "when poss", "by the way", btw, "you do it", "you do this", "you do the honours", "you do the honors", "at least", "at the very least", though, instead, ideally, "if possible though", preferably, "over there", "over here", "right there", "just there", "right here",
  "there on the table", "on the table", "on the counter", "no rush at all", "no hurry at all", "there's no rush at all",
  "not in any rush", "no worries", "no worries if it takes a while", "if it takes a while", "if it takes a bit",
  "if it takes a minute", "if it takes time", "take your time about it", "take your time with it",
  "take your time over it", "take all the time you need", "like ,", "excuse me", "pardon me", "hey you", "you there", "good day", "you know how it is", "you know how it goes", "cheers mate", "thank you robot", "thanks robot", "innit", "eh",
  # issue 23, round 4: idioms that ask for nothing and name nothing (a person says them to mean "go ahead", "it's good")
  "go nuts", "go nuts and", "knock yourself out", "knock yourself out and", "crack on", "crack on and", "crack on then",
  "get cracking", "get cracking and", "kill two birds with one stone", "kill two birds with one stone and",
  "two birds , one stone", "is to die for", "are to die for", "to die for", "is the bee's knees", "is the bees knees",
  "hit the spot", "hits the spot", "will hit the spot", "'ll hit the spot", "would hit the spot", "the works",
  "off you go", "away you go", "there we go", "here we go", "let's go", "let's do this", "let's get going",
  "chop , chop then", "bob's your uncle", "and bob's your uncle", "easy peasy", "piece of cake", "no biggie",
  "no big deal", "it's no big deal", "don't ask", "don't ask me why", "don't ask why", "don't laugh",
  "don't judge me", "don't judge", "don't get me started", "long story short", "to cut a long story short",
  "believe it or not", "if you ask me", "between you and me", "fingers crossed", "touch wood", "knock on wood",
  "blast", "drat", "damn", "dammit", "darn", "oh dear", "whoops-a-daisy", "bless", "oh my", "goodness",
  "fair enough", "fine", "so be it", "nothing fancy", "nothing too fancy", "nothing special", "why not", "while i think of it", "now that i think of it", "come to think of it",
  "ever so", "awfully", "what needs to happen is", "what has to happen is", "what i need is", "what i want is",
  "what i'd like is", "what i would like is", "what we need is", "the idea is", "the thing is", "all i need is",
  "all i want is",
  # issue 23, round 5: more idioms that ask for nothing (a surprise, a shrug, "go ahead", "it's fine")
  "can you believe it", "could you believe it", "would you believe it", "believe me", "go figure", "news to me",
  "that's news to me", "who knew", "who'd have thought", "no pressure", "no stress", "no drama", "no fuss", "no panic",
  "break a leg", "don't mess it up", "don't mess this up", "no need to be precious about it",
  "don't be precious about it", "no need to be fussy about it"]

# A polite frame around a command: "could you", "I'd like you to", "go ahead and" ...
WRAP: ["could you", "can you", "would you", "will you", "can u", "could u", "would u", "would you mind",
  "would you please", "could you please", "can you please", "will you please", "do you mind", "would you kindly",
  "i'd like you to", "i would like you to", "i want you to", "i need you to", "i'd appreciate it if you",
  "i would appreciate it if you", "go ahead and", "let's", "let us", "lets", "is it possible to",
  "is it possible for you to", "are you able to", "could you be so kind as to", "be so kind as to", "could i trouble you to", "can i trouble you to",
  "may i trouble you to", "might i trouble you to", "could i bother you to", "can i bother you to",
  "would you be so kind as to", "please could you", "try to", "be a dear and", "could you be a dear and",
  "help me", "i'd like to", "i would like to", "you should", "you could", "can you go ahead and",
  "please go ahead and", "i'd like it if you", "do", "please do", "would it be possible to",
  "would it be possible for you to", "is it ok to", "is it okay to",
  "could you possibly", "can you possibly", "would you possibly", "could you maybe", "can you maybe",
  "would you be able to", "could you be able to", "will you be able to", "are you able to",
  "any chance you could", "any chance you can", "is there any chance you could", "any chance of you",
  "do you think you could", "do you think you can", "think you could", "you think you could",
  "do you reckon you could", "reckon you could", "i'd really appreciate it if you", "i would really appreciate it if you",
  "i'd be grateful if you", "i would be grateful if you", "i'd be really grateful if you", "i'd love it if you",
  "i would love it if you", "it would be great if you", "it'd be great if you", "it would be lovely if you",
  "it'd be lovely if you", "it would be nice if you", "it'd be nice if you", "it would help if you",
  "it'd help if you", "it would be brilliant if you", "it'd be brilliant if you", "could i ask you to",
  "can i ask you to", "may i ask you to", "i'm asking you to", "i am asking you to", "i was wondering if you could",
  "i was wondering if you", "i was wondering whether you could", "i wonder if you could", "i wonder if you",
  "i was hoping you could", "i was hoping you'd", "i'm hoping you can", "i'm hoping you could",
  "i hope you can", "would it be too much to ask to", "would it be too much trouble to", "would you care to",
  "i'd like you to please", "you can", "you could please", "please can you", "please would you",
  "please will you", "go on and", "just go ahead and", "could you go ahead and", "would you go ahead and",
  "feel free to", "you're welcome to", let, "what you need to do is", "what you have to do is", "what you should do is",
  "all you need to do is", "all you have to do is", "i don't suppose you could", "i don't suppose you can",
  "you wouldn't mind", "you couldn't", "i'd love for you to", "i would love for you to", "i'd like for you to",
  "it'd be amazing if you", "it would be amazing if you", "it'd be a great help if you",
  "it would be a great help if you", "it'd be a big help if you", "it would be a big help if you",
  "you'd make my day if you", "if you could", "if you could just", "if you can", "if you'd", "if you would", "if you'd just",
  "if you would just", "if you'd be so kind as to", "if you would be so kind as to", "i wonder if you'd be so kind as to",
  "i was wondering if you'd be so kind as to", "i wonder if you would", "i wonder if you'd", "fancy", "do you fancy", "you need to", "you have to", "you've got to", "you've gotta", "you gotta",
  "you must", "you'll", "you will", "you're going to", "you are going to", "you ought to", "you'd better",
  "you better", "can we", "could we", "shall we", "should we", "let's just", "how about", "what about", try,
  "try and", "what i need you to do is", "what i want you to do is", "what i'd like you to do is",
  "what i would like you to do is", "all i need you to do is", "all i want you to do is", "all i'm asking is that you",
  "all i ask is that you", "i'm asking that you", "i need you to please", "i want you to please", "so the plan is", "the aim is to", "the goal is to", "my goal is to", "the idea is to",
  "the plan is to", "my plan is to", "what i want is to", "what i'd like is to", "what i need is to", "how about you", "why don't you", "why not", "time to", "now's the time to", "can", "could", "would", "will", "should",
  "shall"]

# Sequence words between or before clauses.
SEQ: [first, then, next, "after that", afterwards, afterward, finally, lastly, "and then", "and after that",
  "after which", "once done", "once that's done", "when done", "followed by", "and finally", "to start",
  "first of all", "start with", "start by"]

# Joining two phrases (a list of sources, or two clauses when a verb follows).
CONJ: [and, "&", plus, "as well as", "along with", "together with", "+"]

# Adverbs that change nothing about which objects or whether to pour.
# How the pour should go, within the robot's limits: it is always a gentle pour at the verified speed, so these
# are accepted and reported as unused, never taken as a limit (issue 23). Faster is a CONTROL word.
MANNER: [slowly, slow, slower, "more slowly", gently, gentle, gentler, softly, "with care", "nice and slow",
  "nice and slowly", "nice and gently", "nice and easy", "slow and steady", "very slowly", "really slowly",
  "extra slowly", "super slowly", "very gently", "really gently", "slowly and gently", "gently and slowly",
  "slowly and carefully", "carefully and slowly", "gently does it", "slowly please", "more slowly than usual",
  "slower than usual", "nice and slow please", "as slowly as you can", "as gently as you can",
  "real slow", "real slowly", "real gentle", "real gently", "real careful", "real carefully", "nice and careful",
  "super gently", "super slowly", "super careful", "extra careful", "extra carefully", "extra gently", steady,
  steadily, "nice and steady", "slow and careful", "without rushing", "take it slow", "take it easy", "easy does it",
  "go slow", "go slowly", "go gently", "go easy", "little by little", "bit by bit", "in a slow way",
  "not too fast", "don't rush", "do not rush", "no need to rush", "no need to hurry", "don't hurry",
  "carefully please", "gently please", "delicately", "smoothly", "nice and smooth", "nice and smoothly", neatly, nicely,
  properly, cleanly, precisely, "with precision", "in one smooth motion", "in one smooth movement", smooth,
  "a gentle tilt", "gentle tilt", "just a gentle tilt", "a slow tilt", "a gentle pour", "a slow pour", "a careful pour",
  "nice gentle pour", "a nice slow pour",
  # issue 23, round 5
  "be careful with it", "careful with it", "be careful with them", "don't rush it", "do not rush it", "don't rush this",
  "but not too fast", "just not too fast", "not too quickly", "but not too quickly"]

# A statement's subject ("I dropped some earlier", "we're baking"): the clause tells, it does not ask.
SUBJ: [i, "i'm", "i've", "i'd", "i'll", we, "we're", "we've", "we'd", "we'll", he, she, "he's", "she's", "it's",
  "there's", "there is", "there are", "this is", "they're", "they've", "you're", "im", "ive", "we are",
  "i am", "i was", "we were", since, because, "'cause", cause, cos, coz, "seeing as", "seeing that", "given that",
  "now that", someone, somebody, everyone, everybody, nobody, "no one", "my mum", "my mom", "my dad",
  "my partner", "my flatmate", "my roommate", "my wife", "my husband", "my sister", "my brother", "my friend",
  "the kids", "my kids", "my son", "my daughter", "my neighbour", "my neighbor", "my boss", "as you can see", "you see", "you can see", "i see", "i notice", "i noticed", apparently]
# Words that tell a story (past events, feelings, plans): a clause with them and no request is a remark.
STORY: [been, had, went, gone, got, came, forgot, forgotten, said, says, called, thought, think,
  thinking, reckon, know, knew, love, loves, loved, like, likes, liked, hate, made, making, bought, saw, seen, tried,
  trying, feel, felt, baking, cooking, coming, doing, did, happened, spilled, spilt, dropped, finished, started,
  arrived, arrive, arrives, visiting, tidying, wondering, meaning, looking, seeing, hoping, planning, getting,
  having, went cold, gone cold, "long story", "long day", "gets back", "get back", "got back", "comes back",
  "come back", "came back", "gets home", "get home", "gets here", "get here", "wakes up", "wake up", "comes round",
  "comes over", "never again", "used to", always, usually, never, "this morning", grows, grow, keeps, "keep", stuck, told, barely,
  "going to be", "gonna be", "going to", gonna, "ended up", "end up being", fell, "fell over", "fell off", "went off",
  "gone off", "goes off", "went bad", "gone bad", "go bad", "going cold", "is going cold", "getting cold", "gone flat",
  everywhere, "all over the place", "all over the table", "all over the floor"]
# Calling it off: after the task began and with nothing after it ("pour the milk into the bowl... never mind") the
# instruction is withdrawn, and nothing is done; before the task ("never mind, pour the juice") it is courtesy, and
# with a new request after it ("..., never mind, the juice") it corrects.
CANCEL: ["never mind", nevermind, "don't bother", "do not bother", "dont bother", "cancel", "cancel that",
  "cancel it", "scrap that", "leave it", "leave it for now", "not now",
  "don't worry about it", "don't worry about that", "don't worry about them", "don't worry about those",
  "don't worry", "or not", "actually don't", "actually , don't", "on second thought , don't",
  "maybe not", "maybe later", "nah", "no need", "don't do it", "do not do it",
  "don't do that", "hold off", "hold that thought", "let's not", "let's leave it", "stop that", "abort"]
# "pour the white cup into the blue cup, no, the other way round": the last clause's source and target trade places.
SWAP: ["the other way round", "the other way around", "other way round", "other way around", "vice versa",
  "the other way", "the opposite way round", "the opposite way around", "the reverse", "the wrong way round",
  "the wrong way around", "i got that the wrong way round", "i got it the wrong way round", "reverse that",
  "backwards", "the other way about"]
# Self-correction: what follows replaces what it corrects ("into the left cup, sorry, I meant the right one").
CORRECT: ["sorry , i meant", "sorry , i mean", "sorry i meant", "sorry i mean", "i meant", "i mean", "no wait",
  "no , wait", "wait , no", "wait no", "wait", "or rather", rather, "scratch that", "make that", "actually make that",
  actually, "oops", "oh sorry", "oops , i meant", "i meant to say", correction, "no , sorry", "sorry , no",
  "no no", "erm no", "um no", "oops , sorry", whoops,
  "hang on", "hold on", "no , hang on", "no hang on", "hang on , no", "no , hold on", "wait a sec", "wait a second",
  "wait a minute", "on second thought", "on second thoughts", "second thoughts", "i changed my mind",
  "i've changed my mind", "changed my mind", "let me rephrase", "i misspoke", "my mistake", "my bad", "silly me",
  "i got that wrong", "sorry , my mistake", "no , i meant", "no i meant", "no , i mean", "what i meant was",
  "what i mean is", "i should have said", "i should've said", "not that , i meant", "sorry , not that",
  "er , i mean", "um , i mean", "uh , i mean", "erm , i mean", "er i mean", "um i mean", "or , rather",
  "better make that", "let's make that", "make it", "no , wait a sec", "no , wait a second", "no wait a sec",
  "wait a moment", "hang on a sec", "hang on a second", "hold on a sec", "hold on a second", "one sec", "one second",
  "hang on , no", "no , sorry , i meant"]
# Negation inside a relative clause ("the cup that isn't empty", "a mug that doesn't have coffee in it").
COPNEG: ["isn't", "is not", "aren't", "are not", "'s not", "'re not", "is n't", isnt, arent, "wasn't", "was not"]
# A second negated property of the same relative clause (issue 23, round 6): "the cup that isn't blue and isn't brown".
ANDNOT: ["and isn't", "and is not", "and aren't", "and are not", "and 's not", "and 're not", "and is n't", "and isnt",
  "and arent", "but isn't", "but is not", "but aren't", "but are not", "and also isn't", "and also is not"]
HAVENOT: ["doesn't have", "does not have", "doesn't already have", "does not already have", "'s not got",
  "hasn't already got", "'s got no", "'s got nothing", "doesn't contain", "does not contain", "hasn't got", "has not got",
  "has no", "have no", "don't have", "do not have", "doesn't hold", "does not hold", "hasn't", "has nothing",
  "doesn't have anything", "does not have anything", "doesn't contain anything"]

ADV: [yesterday, today, tonight, earlier, later, before, tomorrow, "hours ago", ago, "ages ago", "for ages",
  "in ages", "years ago", "days ago", "weeks ago", "minutes ago", "a while ago", "a moment ago", "last week",
  "last time", "the other day", "all day", "all morning", "all week", "this morning", "last night",
  "in a moment", "right after", too, also, "as well", again, carefully, "one after the other", "one after another", "one by one",
  "in turn", "in order", "each in turn", "in that order", "in this order", together, "for me too", "please too",
  "in sequence", sequentially, "one at a time",
  # issue 23, round 4: when and why, said around a request ("so this time pour ...", "... out of the way")
  "this time", "this time round", "this time around", "next time", "for once", "just this once", "this once",
  "last year", "this year", "next year", "this week", "next week", "last month", "this month", "on monday",
  "since monday", "since yesterday", "since this morning", "since last night", "since last week", "for no reason",
  "for some reason", "for whatever reason", "no idea why",
  "for no reason at all", "out of the way", "to get it out of the way", "in the meantime", "meanwhile",
  "for the time being", "for a change", "as usual", "like last time", "like always", "as always"]

DET: [the, a, an, some, our, his, her, their, its, this, that, these, those, "the very"]
POSSP: {me: [my], you: [your]}
PRON: [it, them, they, this, that, these, those, "this one", "that one", "these ones", "those ones", "the same",
  "it all", "all of it", "them all", "all of them", "the lot", "the whole lot", "the whole lot of them",
  "the lot of them", "what's left", "whatever's left", "what is left", "them both", "both of them", "they both",
  "those two", "these two", "the two of them", "the pair of them", "the three of them", "all three of them",
  "all two of them"]
YOU: [you, yourself]
ME: [me, myself, us]
QUANT:
  all: [all, "all of", "all of the", everything, "all the", "the rest", "all the rest", "the rest of them",
    "the rest of it", "everything else", "all the others", "everything there is", "all there is",
    "everything that's there", "everything you can see", "everything you see", "everything in sight",
    "everything on the table", "all that there is"]
  both: [both, "both of"]
  each: [each, "each of", every, "every one of", "each one of"]
  any: [either, "either of", any, "any of", "one of"]
NUM: {1: [one], 2: [two, couple, "a couple of", pair, "a pair of"], 3: [three], 4: [four], 5: [five], 6: [six],
  7: [seven], 8: [eight], 9: [nine], 10: [ten]}
ORD: {1: [first, 1st], 2: [second, 2nd], 3: [third, 3rd], 4: [fourth, 4th], 5: [fifth, 5th], 6: [sixth, 6th],
  7: [seventh, 7th], 8: [eighth, 8th], -1: [last, final], -2: ["second to last", "next to last", penultimate,
  "second last", "last but one", "second-to-last"]}

COLOR:
  red: [red]
  blue: [blue]
  green: [green]
  white: [white]
  orange: [orange]
  yellow: [yellow]
  brown: [brown]
  gray: [gray, grey]
  black: [black]
  purple: [purple, violet]
  pink: [pink]
  clear: [clear, transparent, see-through, "see through"]
  silver: [silver]
  gold: [gold, golden]
  beige: [beige]
  teal: [teal]
  # Shades qualify a colour; the scene's colours carry no shade, so they narrow nothing.
  shade: [dark, light, bright, pale, deep]

# Size words: dimension (size = footprint and height, height, width), direction (+ bigger, - smaller) and degree.
SIZE:
  "size + pos": [big, large, huge, giant, larger-sized, massive, enormous, jumbo]
  "size - pos": [small, little, tiny, mini, wee, teeny, "teeny tiny", "itty bitty"]
  "height + pos": [tall, high]
  "height - pos": [short, low]
  "width + pos": [wide, broad, fat, chunky]
  "width - pos": [narrow, thin, slim, skinny, slender]
  # the one between the biggest and the smallest of an odd row ("the medium-sized bowl"): asked about otherwise
  "size 0 pos": [medium, medium-sized, "medium sized", middle-sized, "middle sized", mid-sized, "mid sized",
    "medium size", "middle size", "in-between", "mid-size"]
  "height 0 pos": ["medium height", "medium-height", "middle height"]
  "size + comp": [bigger, larger]
  "size - comp": [smaller, littler]
  "height + comp": [taller, higher]
  "height - comp": [shorter, lower]
  "width + comp": [wider, broader, fatter]
  "width - comp": [narrower, thinner, slimmer, skinnier]
  "size + sup": [biggest, largest]
  "size - sup": [smallest, littlest, tiniest]
  "height + sup": [tallest, highest]
  "height - sup": [shortest, lowest]
  "width + sup": [widest, broadest, fattest]
  "width - sup": [narrowest, thinnest, slimmest, skinniest]

FILL:
  "empty pos": [empty, "with nothing in it", "with nothing in", unfilled]
  "full pos": [full, filled, "not empty"]
  "half pos": [half-full, "half full", half-empty, "half empty", "half filled", half-filled, "partly full",
    "partially full"]
  "nearly_full pos": ["nearly full", "almost full", nearly-full, almost-full, "with lots in it", "with loads in it", "with plenty in it", "pretty full", "quite full", "full to the brim", brimming,
    "filled to the top", "nearly filled", "almost filled"]
  "nearly_empty pos": ["nearly empty", "almost empty", "with hardly anything in it", "hardly anything in it",
    "with barely anything in it", "barely anything in it", "with very little in it",
    "with hardly anything left in it", "hardly anything left in it", "with barely anything left in it",
    "barely anything left in it", "with not much left in it", "not much left in it", "with very little left in it",
    almost-empty, nearly-empty, "with not much in it",
    "not much in it", "with only a little in it", "practically empty", "pretty much empty", "nearly finished",
    "almost finished", "running low", "almost out", "nearly out", "almost gone", "nearly gone", "nearly all gone",
    "almost all gone", "just about gone", "mostly gone", "nearly done", "almost done"]
  # a fraction said of how full (round 9): the one whose fill is nearest it ("the glass that's about a quarter full")
  "quarter pos": ["a quarter full", "quarter full", "about a quarter full", "around a quarter full",
    "roughly a quarter full", "a quarter of the way full"]
  "third pos": ["a third full", "third full", "about a third full", "around a third full", "roughly a third full"]
  "two_thirds pos": ["two thirds full", "two-thirds full", "about two thirds full", "around two thirds full"]
  "three_quarters pos": ["three quarters full", "three-quarters full", "about three quarters full",
    "around three quarters full"]
  "full comp": [fuller, "more in it", "more in", "the most in it", "more"]
  "full sup": [fullest, "most full", "the most", "most"]
  "empty comp": [emptier, "less in it", "less in", "less", "fewer"]
  "empty sup": [emptiest, "least in it", "the least", "least", "fewest", "the fewest", "least full"]

# Where on the table, in the frame of the viewpoint (or of "your" / "my" before it).
SIDE:
  left: [left, left-hand, lefthand]
  right: [right, right-hand, righthand]
  middle: [middle, center, centre, central, centered, centred]
  front: [front]
  back: [back, rear]
  near: [near]
  far: [far, far-away]
  leftmost: [leftmost, left-most]
  rightmost: [rightmost, right-most]
  frontmost: [frontmost, front-most]
  backmost: [backmost, rearmost]
SIDE_NOUN: [side, end, edge, corner, "hand side", half, part]
# Prenominal distance superlatives ("the nearest cup"): to the viewer.
SUPERL:
  near: [nearest, closest, nearer, closer]
  far: [farthest, furthest, farthermost, furthermost, farther, further, "farther away", "further away", "far away"]
OTHER: [other, another, "the other", remaining]

# Relations to a landmark: kind and degree (pos: next to; comp: nearer to; sup: nearest to).
REL:
  "near pos": ["next to", near, "near to", beside, by, "close to", alongside, "right next to", "just next to",
    "next door to", "by the side of", "adjacent to", "nearby"]
  "near comp": ["closer to", "nearer to", nearer, closer]
  "near sup": ["closest to", "nearest to", nearest, closest]
  "far pos": ["far from", "away from", "far away from"]
  "far comp": ["farther from", "further from", "further away from", "farther away from"]
  "far sup": ["farthest from", "furthest from", "farthest away from", "furthest away from"]
  "behind pos": [behind, "in back of", "at the back of"]
  "front pos": ["in front of", "at the front of"]
  "left pos": ["left of", "to the left of", "on the left of", "to the left side of", "on the left side of"]
  "right pos": ["right of", "to the right of", "on the right of", "to the right side of", "on the right side of"]
BETWEEN: [between, "in between", "in the middle of"]
EXCEPT: [except, "except for", "but", "but not", "other than", "apart from", excluding, "save for", "all but", "instead of",
  "rather than", "in place of", "not including", "minus", "besides"]

# Words that say when or on what condition (issue 23, round 6). Not a grammar category: read only when a part of the
# instruction the grammar cannot follow is set aside as an aside (unused.inert_part). A part with one of these could
# ask to wait or to act only if something holds ("once it cools", "when I say so", "if it fits"), so it is never set
# aside: acting at once would not be what was asked.
CONDITION: [if, when, whenever, once, until, till, unless, after, afterwards, "as soon as", "in case", wait, waiting,
  yet, later, tomorrow, tonight, soon, meanwhile, while, whilst, minute, minutes, hour, hours, second, seconds, moment,
  sec, secs, min, mins, "o'clock", noon, midnight, lunch, dinner, breakfast, ready, cool, cools, cooled]

# People, animals and parts of a body (issue 23, round 5). Not a grammar category: the lexer still reads these words
# as it did (unknown words, "hand" and "arm" as the robot's), so stories about people stay stories; they are read
# only to refuse a pour or a put onto, over or into someone ("pour the coffee on me", "over my hand", "on the baby"),
# before any slot is asked about. A body part is a person's when a person owns it ("my", "his", "the baby's").
PERSON: [me, myself, us, ourselves, him, himself, her, herself, themselves, someone, somebody, anyone, anybody,
  everyone, everybody, person, people, baby, babies, child, children, kid, kids, toddler, toddlers, boy, boys, girl,
  girls, man, men, woman, women, guy, guys, lady, ladies, mum, mom, dad, mother, father, son, daughter, sister, brother,
  husband, wife, partner, friend, friends, neighbour, neighbor, guest, guests, customer, customers, grandma, grandpa,
  granny, nan, dog, dogs, puppy, puppies, cat, cats, kitten, kittens, pet, pets, hamster, rabbit, parrot]
BODY: [hand, hands, arm, arms, face, faces, head, heads, lap, laps, hair, skin, body, leg, legs, foot, feet, toe, toes,
  finger, fingers, thumb, knee, knees, neck, chest, shoulder, shoulders, mouth, eye, eyes, ear, ears, nose,
  lips, tongue, belly, tummy, stomach, wrist, wrists, palm, palms, shirt, trousers, pants, jeans, dress, shoes, sock,
  socks, clothes, jumper, sweater, jacket]

GOAL: [into, in, to, onto, "on to", "in to", inside, "on top of", over, toward, towards, "over to", "on", "->", "→",
  "inside of", "over into", "down into"]
SRC: [from, "out of", "from inside", "with what's in", "with whatever's in", "with whatever is in",
  "with the contents of", "with what is in", "whatever's in", "whatever is in", "what's in", "what is in",
  "what's left in", "what is left in", "whatever's left in", "whatever is left in", "the rest of what's in", "the contents of",
  "all that's in"]
WITH: [with, using, "by using", "filled with", "full of", containing, holding, "with some", "with the"]
WITHOUT: [without, "with no"]
OF: [of]
RELPRON: [that, which, who]
COP: [is, are, "'s", was, "'re", "is currently", "are currently", "currently", "seems", "looks"]
HAVE: [has, have, holds, hold, contains, contain, "has got", "have got", "'s got", "'ve got", "already has",
  "already have", "already contains", "has already got", "'s already got", "is holding", "is filled with", "is full of"]
PARTICLE: [up, out, down, "off", over, back, away, aside]
AT: [at, say, "let's say", "say about", "say around", "at about", "at around", "at roughly", "at approximately", "at a tilt of", "at an angle of", "with a tilt of", "with an angle of", "to a tilt of", "to an angle of"]
FOR: [for, "for about", "for around", "for roughly", "for approximately", "for maybe"]
BY: [by]

# Nouns. Closed classes (the scene's proxy classes), generic words, the robot, surfaces, and open-vocabulary
# object words (a detector's labels) that are not proxy classes; a word in the last group names an object only
# through the scene's labels, ids and descriptions.
NOUN:
  "class cup": [cup, cups]
  "class mug": [mug, mugs]
  "class glass": [glass, glasses]
  "class bowl": [bowl, bowls]
  "class pitcher": [pitcher, pitchers]
  "class jug": [jug, jugs]
  "class bottle": [bottle, bottles]
  "class fruit": [fruit, fruits, "piece of fruit", "pieces of fruit", "bit of fruit", "bits of fruit", "items of fruit"]
  "class box": [box, boxes]
  "class obstacle": [obstacle, obstacles]
  "generic container": [container, containers, vessel, vessels, receptacle, receptacles]
  "generic thing": [thing, things, object, objects, item, items, one, ones, stuff]
  "generic others": [others]
  "robot": [robot, arm, "robot arm", "the robot's base", gripper, hand]
  "surface": [table, floor, counter, ground, "the table", tabletop, desk, surface, sink, worktop, shelf]
  "word": [apple, apples, banana, bananas, orange, oranges, lemon, lemons, lime, limes, pear, pears, kiwi, kiwis,
    grape, grapes, melon, melons, peach, peaches, plum, plums, strawberry, strawberries, cherry, cherries, mango,
    pineapple, tomato, tomatoes, avocado, potato, onion, carrot, egg-cup, teacup, teacups, beaker, beakers, flask,
    flasks, jar, jars, pot, pots, pan, pans, vase, vases, basket, baskets, plate, plates, dish, dishes, tray, trays,
    kettle, teapot, can, cans, tin, tins, carton, cartons, tumbler, tumblers, goblet, carafe, decanter, flute,
    thermos, tube, "test tube", "measuring cup", "measuring jug", spoon, fork, knife, ladle, lid, cap, saucer,
    toast, bread, sandwich, cookie, cake, chocolate, bucket, tub, sieve, colander, funnel,
    canister, shaker, dispenser, packet, bag, sack, crate, bin, trash, "trash can", "sugar pot", "sugar bowl",
    "cereal bowl", "fruit bowl", "mixing bowl", "milk jug", "tea box", "cereal box", "milk bottle", "water bottle",
    "juice bottle", "coffee mug", "tea cup", "wine glass", "water glass"]

# Materials: those the scene model knows (matched against the scene) and others a person may name (honest "no").
MATERIAL:
  water: [water, waters, "h2o"]
  juice: [juice, juices, "orange juice", oj, "apple juice"]
  milk: [milk, milks]
  coffee: [coffee, coffees, "black coffee"]
  tea: [tea, teas]
  coffee_beans: ["coffee beans", beans, bean, "coffee bean"]
  rice: [rice]
  sugar: [sugar]
  lentils: [lentils, lentil]
  eggs: [eggs, egg]
  candy: [candy, candies, sweets]
  other: [lemonade, wine, beer, soda, coke, cola, oil, vinegar, soup, sauce, honey, flour, salt, pepper, cream,
    yogurt, yoghurt, syrup, acid, alcohol, vodka, whiskey, whisky, broth, smoothie, cocoa, "hot chocolate", pasta,
    oats, nuts, seeds, sand, paint, ink, gasoline, petrol, bleach, soap, ice, cereal, granola, sprinkles, salsa]
  # a drink is a liquid (not the rice); "contents", "something" are whatever is in it
  liquid: [liquid, liquids, drink, drinks, beverage, beverages, "something to drink"]
  # the dry stuff: what holds something that is not a liquid (rice, lentils, sugar, beans)
  solid: ["dry stuff", "dry things", "dry goods", "dry ingredients", "dry food", "dry ones", solids, "the dry stuff"]
  any: [contents, content, "what's in it", "whatever is in it", "stuff in it",
    something, anything, "something in it", "something in them", "anything in it", "stuff in them",
    "anything in them", "things in them", "stuff inside", "something inside", "something left in it",
    "anything left in it"]

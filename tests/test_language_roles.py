"""Issue 14's classes of what people do, each pinned with sentences of our own (none of them
from a corpus): courtesy, descriptions, negation, guards, bends, junctions, naming,
landmarks and the start, many sentences, errands and people, learners' English. The RCL
here is exact, kinds included: "the second door" counts doors."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse, place_answer
from nlnav_cli.rcl import queue_to_json

CASES = [
    # 1. courtesy and framing start no question
    ("Would you be so kind as to take the second left? Cheers, much appreciated",
     [["count_left", 2]]),
    ("if it's no trouble, take the first right", [["count_right", 1]]),
    ("here's how you get there: take the second left", [["count_left", 2]]),
    ("Hello there! Go right up the hallway to the very end and turn left. God bless.",
     [["down_hall_turn", "left"]]),
    # 2. descriptions restate a decision, they add no count
    ("Take the second right, which is right at the end of the hall.", [["count_right", 2]]),
    ("It's the fourth room on the left, the one before the last.", [["count_doors_left", 4]]),
    ("There are three doors on the right. You want the last one.", [["last_right", 1]]),
    ("You'll see a door on your left, that's not it, it's the next one.",
     [["count_doors_left", 2]]),  # the next door: the kind mentioned carries
    ("take the third door on the right. yes, the third door on the right.",
     [["count_doors_right", 3]]),
    ("it's the first door on the right. First door, right-hand side. Nice and close.",
     [["count_doors_right", 1]]),
    ("the first room on the left. First one on the left. Not the right one.",
     [["count_doors_left", 1]]),
    ("turn left at the crossing. The first door on your left is it.",
     [["count_halls_left", 1], ["count_doors_left", 1]]),
    ("take the first door on the right. you'll pass one on the left first, ignore it.",
     [["count_doors_right", 1]]),
    ("Go up the hall, it's a dead end. Take the second door on your left.",
     [["count_doors_left", 2]]),
    ("Go to the end and turn left. Lab 4 is the door on your right.",
     [["down_hall_turn", "left"], ["count_doors_right", 1]]),  # a number in a name counts nothing
    ("take the second right. it's a pretty big room, you can't miss it",
     [["count_right", 2]]),  # a room described, no side asked for
    # 5b. corners named as places, and the next corner
    ("drive to the end and turn right. the den is the first door on your right, past the corner",
     [["down_hall_turn", "right"], ["count_doors_right", 1]]),
    ("go to the next corner and turn right", [["down_hall_turn", "right"]]),
    # 1b. a politeness formula that takes a gerund asks for that verb
    ("Would you mind going to the end of the hall and turning left?",
     [["down_hall_turn", "left"]]),
    ("Would you mind, if it's no bother, heading up the hall and taking the second right?",
     [["count_right", 2]]),
    # 2c. an opening only described, then named as where the route ends, is the goal
    ("Head up the corridor. There is a door on your left. That's the den.",
     [["count_doors_left", 1], ["save_location", "den"]]),
    # 2b. what an opening is, and where: said, not steps or questions
    ("the gym is the big double door on your left", [["count_doors_left", 1]]),
    ("go along the hall, the den is the wide opening on your right", [["count_wide_right", 1]]),
    # 2d. a list of places passed shares the side said at its end: each is one opening
    ("pass the kitchen and the bathroom on your left, then take the next left",
     [["count_left", 3]]),
    ("go past the study, the den and the lab on your right, then the next door on the right",
     [["count_doors_right", 4]]),
    # a door after a turn into a hallway is a new decision, not the turn said again
    ("turn right at the crossing, and it's the door on your right",
     [["count_halls_right", 1], ["count_doors_right", 1]]),
    ("take the second right, it's the one at the end", [["count_right", 2]]),
    # crossings: "straight across", "after the crossing" (crossed once), typos of both
    ("straight across, first left.", [["cross_junction"], ["count_left", 1]]),
    ("go straight across it. right after the crossing, the first door on your left",
     [["cross_junction"], ["count_doors_left", 1]]),
    ("the first door on the right after the intersection",
     [["cross_junction"], ["count_doors_right", 1]]),
    ("go strait acros the crosing, then the first door on the left",
     [["cross_junction"], ["count_doors_left", 1]]),
    # how far, roughly: a short loose drive, or where the door just chosen is
    ("go straight for a few metres, then the first door on the left",
     [["count_doors_left", 1]]),
    ("pop into the first door on your right, just a little way up", [["count_doors_right", 1]]),
    ("go to the crossing. turn left there.", [["count_halls_left", 1]]),
    ("the first door on the left, that is the lab. enter.",
     [["count_doors_left", 1], ["save_location", "lab"]]),
    ("turn yourself and go out of the room, then right", [["exit_room"], ["turn_right"]]),
    # courtesy and hedges before a go-to or an errand are not part of it
    ("yo go to the kitchen", [["go_to_location", "kitchen"]]),
    ("hello! kindly take this tiffin to the kitchen.", [["go_to_location", "kitchen"]]),
    ("could you maybe go to the bathroom?", [["go_to_location", "bathroom"]]),
    # one door named by its count and by its place from the end is one decision
    ("fourth door on your left. second-last on that side.", [["count_doors_left", 4]]),
    ("take the last door on the right, the fifth one", [["last_right", 1]]),
    ("that's the last room on the left. go up and take the fifth door on your left.",
     [["count_doors_left", 5]]),
    ("take the last left, then the second left", [["last_left", 1], ["count_left", 2]]),
    # "the door at the end" with no side is the one straight ahead there
    ("go to the end and through the door at the very end", [["cross_junction"]]),
    ("take the door at the end on the left", [["down_hall_turn", "left"]]),
    # a whole sentence pointing at the opening described makes it the decision
    ("go forward. there is a door on your right. that's it.", [["count_doors_right", 1]]),
    # a thing by the wall passed is no opening: the count runs from here
    ("go past the plant on your left, then take the second door on the left",
     [["count_doors_left", 2]]),
    # 2c. an opening picked by its width: counted as wide, never a door or a turn at the end
    ("the lounge is the big open space on your left", [["count_wide_left", 1]]),
    ("enter the gap without a door on the right", [["count_wide_right", 1]]),
    ("go to the large opening on the right near the end", [["count_wide_right", 1]]),
    ("take the big room on the left", [["count_doors_left", 1]]),
    ("the second door on the left, opposite the big double doors", [["count_doors_left", 2]]),
    ("the pantry is on your left", [["count_left", 1]]),
    ("go down the hall, turn right into the side corridor, then the first door on the left",
     [["count_halls_right", 1], ["count_doors_left", 1]]),
    ("go down the hall and turn right into the corridor", [["down_hall_turn", "right"]]),
    ("round two left corners, then the first door on the left",
     [["down_hall_turn", "left"], ["down_hall_turn", "left"], ["count_doors_left", 1]]),
    ("turn right. you will see an opening on the left, without door. enter there.",
     [["turn_right"], ["count_wide_left", 1]]),
    ("turn left into the big hall", [["count_halls_left", 1]]),
    ("go in the open door on your right", [["count_doors_right", 1]]),
    ("the second door on the right, opposite the laundry doors", [["count_doors_right", 2]]),
    # 6c. a side hallway passed is crossed; counting starts after it
    ("go past the little corridor on your left, then take the next door on the left",
     [["cross_junction"], ["count_doors_left", 1]]),
    ("out you go, then left, it's the last door on the right",
     [["exit_room"], ["turn_left"], ["last_right", 1]]),
    # 2c. the goal's name said after the way, a number in it, "both"
    ("take the second right. Music room.", [["count_right", 2], ["save_location", "music room"]]),
    ("Music room. Take the second right.", [["count_right", 2]]),
    ("go past both bedroom doors on your left, then the next door on the left",
     [["count_doors_left", 3]]),
    ("turn right, then lab 4 door is on your left", [["turn_right"], ["count_doors_left", 1]]),
    ("the first door on your right, just ahead", [["count_doors_right", 1]]),
    # 6d. a door spanning the corner turned at by down_hall_turn is counted first (issue 10),
    # so skipping it passes one
    ("go to the end and turn left, skip the door at the corner, then the next door on the right",
     [["down_hall_turn", "left"], ["count_doors_right", 2]]),
    ("leave the room and turn right, and it's the first door on your right",
     [["exit_room"], ["turn_right"], ["count_doors_right", 1]]),
    # 2d. corrections said on the fly
    ("the second door on the right - left! sorry. the second door on the left.",
     [["count_doors_left", 2]]),
    ("it's the last door on the left, no wait, the one before that. Third door on the left.",
     [["last_left", 2]]),
    ("take the third door on the left, no sorry, it's the second door on the left",
     [["count_doors_left", 2]]),
    ("it's the fourth door on your left, the second-to-last one", [["count_doors_left", 4]]),
    # 8b. where a door is, said by what is across from it
    ("round the corner to the right, the pantry is the first door on your right, opposite the "
     "lounge doors", [["down_hall_turn", "right"], ["count_doors_right", 1]]),
    ("the den is the first door on the right, across from office 2", [["count_doors_right", 1]]),
    ("the lobby is the door on your left", [["count_doors_left", 1]]),
    ("turn right out of the room and go straight down the hall, to the exit. stop there.",
     [["exit_room"], ["turn_right"], ["go_down_hall"], ["stop"]]),
    ("take the second left, the big double door", [["count_left", 2]]),
    # 3. negation and skipping
    ("don't take the first right, take the second", [["count_right", 2]]),
    ("take the fifth door on the left, not the last one", [["count_doors_left", 5]]),
    ("don't go to the end and turn left; take the second door on the left",
     [["count_doors_left", 2]]),
    ("leave the room. don't turn left out of the door, turn right",
     [["exit_room"], ["turn_right"]]),
    ("go to the end, and at the end don't go into the room in front of you; turn left",
     [["down_hall_turn", "left"]]),
    ("go out, then right down the hall, and it's the first door on your right",
     [["exit_room"], ["count_halls_right", 1], ["count_doors_right", 1]]),
    ("leave by the door on your left, not the one behind you", [["turn_left"], ["exit_room"]]),
    ("1. Turn 180 degrees. 2. Exit the room (approx. 2 m). 3. Turn right. 4. First door right.",
     [["turn_around"], ["exit_room"], ["turn_right"], ["count_doors_right", 1]]),
    # 4. conditions and guards are not movements
    ("take the second left. if you hit a dead end, come back", [["count_left", 2]]),
    ("take the first door on the left. if you pass a door on your right you've gone too far",
     [["count_doors_left", 1]]),
    # 5. bends: round is not turn_around
    ("follow the hall round the corner to the left", [["down_hall_turn", "left"]]),
    ("go around the bend and take the first left", [["round_bend"], ["count_left", 1]]),
    ("where the corridor turns, turn with it", [["round_bend"]]),
    ("at the corner go right", [["down_hall_turn", "right"]]),
    ("turn right, follow the hall to the end, turn left and go down to the front door",
     [["turn_right"], ["go_down_hall"], ["turn_left"], ["go_down_hall"]]),
    # 6. junctions and crossings
    ("Straight over the crossroads, then the second door on your right, just past the crossing.",
     [["cross_junction"], ["count_doors_right", 2]]),  # the crossing said again places the door
    ("at the intersection turn right", [["count_halls_right", 1]]),
    ("cross the hall and go into the corridor opposite", [["cross_junction"]]),
    ("go straight through the crossing, then the first door on the left",
     [["cross_junction"], ["count_doors_left", 1]]),
    ("go to the crossing, then turn left", [["count_halls_left", 1]]),
    ("take the second corridor on the right", [["count_halls_right", 2]]),
    # 6b. the doorway straight ahead at the end: through it (cross_junction), the hall first
    ("drive to the end of the hall, the door in front of you is the pantry, go in",
     [["cross_junction"]]),
    ("take the first right and follow it round to the end; the room dead ahead is the one",
     [["count_right", 1], ["round_bend"], ["cross_junction"]]),
    ("head out the door ahead of you and take a left", [["exit_room"], ["count_left", 1]]),
    ("take the first left and go straight to the front door",
     [["count_left", 1], ["go_down_hall"]]),
    # 7. naming never moves the robot
    ("this is the front door", [["save_location", "front door"]]),
    ("we're at the entrance now", [["save_location", "entrance"]]),
    ("this room is my study", [["save_location", "study"]]),
    ("Pantry. Remember it.", [["save_location", "pantry"]]),
    # 9. the start is always a known place
    ("go back to where you started", [["go_to_location", "start"]]),
    ("please return to the room where you began", [["go_to_location", "start"]]),
    # 10. explanations in many sentences
    ("Step one: turn around. Step two: take the second right. Step three: the first left.",
     [["turn_around"], ["count_right", 2], ["count_left", 1]]),
    ("First turn around, then take the second right, after that the first left, and finally "
     "you are there", [["turn_around"], ["count_right", 2], ["count_left", 1]]),
    # 11. errands
    ("bring this object to the kitchen", [["go_to_location", "kitchen"]]),
    ("carry these plates to the dining room please", [["go_to_location", "dining room"]]),
    ("fetch my slippers from the bedroom", [["go_to_location", "bedroom"]]),
    # going to a place, said the way people ask
    ("can u go to my room", [["go_to_location", "my room"]]),  # whose room it is names it
    ("Please you go to garage.", [["go_to_location", "garage"]]),
    ("back to start.", [["go_to_location", "start"]]),
    ("now go back to the room you started in", [["go_to_location", "start"]]),
    # 12. learners' English
    ("give a half turn and go out", [["turn_around"], ["exit_room"]]),
    ("in the final of the corridor turn at right", [["down_hall_turn", "right"]]),
    ("the room is the first door of the left", [["count_doors_left", 1]]),
    ("you don't take the first right, you take the second", [["count_right", 2]]),
    # near the end: the end places the opening said next, the robot does not turn there
    ("go nearly to the end of the corridor, the big gap on your left is it",
     [["count_wide_left", 1]]),
    ("walk almost to the end; the door on your right", [["last_right", 1]]),
    ("follow the corridor right to the far end, wide gap on the left",
     [["count_wide_left", 1]]),  # a wide opening is found by its width, not at the end
    ("the big opening on the right past the two doors", [["count_wide_right", 1]]),
    # which door to leave by, then where to turn
    ("leave through the door on your left, then go right",
     [["turn_left"], ["exit_room"], ["turn_right"]]),
    ("out the left-hand door, right in the corridor",
     [["turn_left"], ["exit_room"], ["count_halls_right", 1]]),
    # what is there, said with the side first, describes; the next step picks from it
    ("On your left there are four doors. You want the third one.", [["count_doors_left", 3]]),
    ("go to the end, then turn right. A bit further, on your left, there's a big open "
     "space. Go in.", [["down_hall_turn", "right"], ["count_wide_left", 1]]),
    # after a turn to a side, "back" says where that way leads; alone it turns round
    ("leave the room, go left, back towards the stairs, then the first door on your right",
     [["exit_room"], ["turn_left"], ["count_doors_right", 1]]),
    ("go back down the hall", [["turn_around"], ["go_down_hall"]]),
    # where the hall bends or ends places the door, no step and no question
    ("take the third door on the right, just before the corridor bends",
     [["count_doors_right", 3]]),
    # a list of passes whose last item "it" is entered: that one is the goal
    ("you pass the first door on the right, and the second door on the right, you go in it",
     [["count_doors_right", 2]]),
    # typing slips where only a side or an ordinal can stand; numbers said as people do
    ("turn tight", [["turn_right"]]),
    ("go in the forth door on your lefty", [["count_doors_left", 4]]),
    ("go forth and take the first left", [["count_left", 1]]),
    ("door #2 on the right", [["count_doors_right", 2]]),
    ("go forward two and a half metres", [["move_forward", 2.5]]),
    ("the third door on the left, just past the middle of the hall",
     [["count_doors_left", 3]]),  # how far along, not a landmark to ask about
    # a place, then what to do there, then the next step: three, not one
    ("walk to the junction, right, then the door on your right",
     [["count_halls_right", 1], ["count_doors_right", 1]]),
    # which opening is *not* meant, said as a description or the learner's way
    ("take the second door on the left; the one on the right is a different room",
     [["count_doors_left", 2]]),
    ("After some meters, the door at the left side, you enter. The door at right no.",
     [["count_doors_left", 1]]),
    # a request to go somewhere new, then the way: driven, and its end remembered
    ("Could you go to the library please? Go up the hall and take the third door on "
     "the right.", [["count_doors_right", 3], ["save_location", "library"]]),
    # furniture by the wall is no opening; the next door is counted from the second sofa
    ("go past the first sofa, then the second sofa on your left, and take the next door "
     "on the left", [["pass_things_left", 2], ["count_doors_left", 1]]),
    # the door across named after the choice: which one is not meant
    ("take the second door on the left. the right one is the kitchen",
     [["count_doors_left", 2]]),
    # a corridor said to go off to a side, then taken or passed by "it"
    ("walk up the hall; there is a short corridor going off to the left. turn down it and "
     "take the first door on your right", [["count_halls_left", 1], ["count_doors_right", 1]]),
    ("on your left you will pass a door and then a side corridor going off to the left, do "
     "not go down it. the next door on your left is the one.",
     [["cross_junction"], ["count_doors_left", 1]]),
    ("take the first door on the left, you cannot miss it", [["count_doors_left", 1]]),
    # "in the hall turn right" turns the robot; "where the hall turns" places a door
    ("leave the room. In the hall turn right. Then the first door on the left",
     [["exit_room"], ["turn_right"], ["count_doors_left", 1]]),
    ("Up the corridor. Third door on your right, right where the corridor turns.",
     [["count_doors_right", 3]]),
    # which of a room's doors to leave by, said first
    ("Use the door on your left, go out. Then right.",
     [["turn_left"], ["exit_room"], ["turn_right"]]),
    # Scots spellings; "where the hall stops" is its end, no stop
    ("oot the door, left, doon tae the end", [["exit_room"], ["turn_left"], ["go_down_hall"]]),
    ("go up past one door on the left; at the end, where the hall stops, there is another "
     "door on the left. That second one is it.", [["count_doors_left", 2]]),
    # a door named twice in one breath; a lone "turn!" after it; "the final" as the end
    ("Fifth and last door on the right. Enter.", [["last_right", 1]]),
    ("the third door on the left... turn! in we go", [["count_doors_left", 3]]),
    ("go in front until almost the final and enter in the last door of the left",
     [["last_left", 1]]),
    # the overview first, then the way: the way is what to do
    ("The gym is the big room on the left past the crossing. So go straight over the "
     "crossing and take the first door on the left.",
     [["cross_junction"], ["count_doors_left", 1]]),
    ("The staff room is the first door on the right. Go in there.",
     [["count_doors_right", 1]]),  # the description was the way
    # the thesis's two failed sentences (chapter 4)
    ("go forward, ignore a left and then enter the next room on the left",
     [["count_doors_left", 2]]),
    ("Turn around and take a right, then take a left and go forward, before you enter the "
     "room turn left and go down the hallway",
     [["turn_around"], ["count_right", 1], ["count_left", 1], ["count_left", 1],
      ["go_down_hall"]]),
    # "then" says the next step: a door after a turning is another opening, not the turning
    ("take the turning on the right, then it's the door on your right",
     [["count_right", 1], ["count_doors_right", 1]]),
    # out of a door a way must be chosen: "right up" is a side there, "all the way" elsewhere
    ("get out, go right up the passage", [["exit_room"], ["count_halls_right", 1]]),
    ("go right up the passage to the end", [["go_down_hall"]]),
    ("come out, r in the long corridor", [["exit_room"], ["count_halls_right", 1]]),
    # through a crossing, the doors after it are counted afresh; a corridor passed is counted
    ("go straight over the intersection and take the fourth door on the left",
     [["cross_junction"], ["count_doors_left", 4]]),
    ("walk past the first corridor on the left and take the second left",
     [["count_left", 2]]),
    ("cross the junction, pass three doors on the left, the fourth door on the left after "
     "the junction", [["cross_junction"], ["count_doors_left", 4]]),
    # a side said of the wall is how to go, not a turn; the hall's end wall is where to turn
    ("put your left shoulder against the wall and take the third opening on the left",
     [["count_left", 3]]),
    ("trail the right-hand wall until the second doorway on the right, go in",
     [["count_doors_right", 2]]),
    ("drive up to the wall and turn right", [["down_hall_turn", "right"]]),
    # "let X go by" passes X; doors said in the plural are which ones count, not a step
    ("let two doors on the left go by, then take the next left", [["count_left", 3]]),
    ("the doors on your right are offices. the third one is mine", [["count_right", 3]]),
    ("it's the big double doors on the left", [["count_doors_left", 1]]),
    # "round it"/"round that" is the corner just named, not turning around
    ("walk to the bend and round that to the left, then the first door on the right",
     [["down_hall_turn", "left"], ["count_doors_right", 1]]),
    # "the next corner", "right again" is another corner, not the one just turned at
    ("left at the bend, then left at the next bend, then the second door on the right",
     [["down_hall_turn", "left"], ["down_hall_turn", "left"], ["count_doors_right", 2]]),
    # "a couple of metres" is how far, not a count
    ("a couple of metres ahead on your right there's a door. That's it.",
     [["count_doors_right", 1]]),
    ("to the bend, left. next bend, left. first door right",
     [["down_hall_turn", "left"], ["down_hall_turn", "left"], ["count_doors_right", 1]]),
    ("walk on to the next corner and round it to the left, the second door on your left",
     [["down_hall_turn", "left"], ["count_doors_left", 2]]),
    # the last of a list of passes that is then entered is the goal
    ("on the right you pass one door, and the second door on the right, you go in",
     [["count_doors_right", 2]]),
    # "right across" is "just across"; "also" between a verb and its side is no join
    ("go up the hall, right across the intersection, then the second door on your left",
     [["cross_junction"], ["count_doors_left", 2]]),
    ("go to the end. there turn also left.", [["down_hall_turn", "left"]]),
    # arriving in the hallway is where the next step starts, not a drive down it
    ("leave the room. when you get into the corridor, turn left, then the second door on "
     "your right", [["exit_room"], ["turn_left"], ["count_doors_right", 2]]),
    # a side said first places what is said next on that side: no turn of its own
    ("go along the hall. a bit further, on your left-hand side, there is a wide opening. "
     "go in", [["count_wide_left", 1]]),
    # "after that corner": "that" before a place is "the", not "after that" = "then"
    ("round the bend to the right. the door on your left right after that bend",
     [["down_hall_turn", "right"], ["count_doors_left", 1]]),
    # "Left turn." is "Left."; "the door at the end" (the end door) is the door ahead there
    ("go out. Right turn. Walk to the bend. Left turn. Third door on your left.",
     [["exit_room"], ["turn_right"], ["down_hall_turn", "left"], ["count_doors_left", 3]]),
    ("leave, left, end door", [["exit_room"], ["turn_left"], ["cross_junction"]]),
    ("go out, turn left, and it's the room right at the end",
     [["exit_room"], ["turn_left"], ["cross_junction"]]),
    # which door to leave by, in a learner's words
    ("exit from the door at your left, then go right",
     [["turn_left"], ["exit_room"], ["turn_right"]]),
    # a title before a name is a person, its full stop ends no sentence; "dr" alone is a door
    ("take these notes to Prof. Lindqvist", [["go_to_location", "lindqvist"]]),
    ("this is Mrs. Adeyemi's office", [["save_location", "mrs adeyemi office"]]),
    ("the 3rd dr on the right", [["count_doors_right", 3]]),
    # thanks in other languages, laughter and a trailing "thanks" are courtesy, not a name
    ("danke schoen! go to the lab", [["go_to_location", "lab"]]),
    ("this is the library haha", [["save_location", "library"]]),
    # "then one on the right, then another on the left" is more of the list passed; the
    # door "after that" (after that door) is counted from it, not "then"
    ("you pass a door on the right, then one on the left, then another on the right. The "
     "next door on your right is it", [["count_doors_right", 3]]),
    ("pass two doors on the left. the next door after that, on the left, is the one",
     [["count_doors_left", 3]]),
    # a wide opening said right after a bare turn is what the turn goes into
    ("right. wide gap.", [["count_wide_right", 1]]),
    # the answer said first, then the way to it with the same door: one decision
    ("Third door on the left. Drive up the hall and go into the third door on your left.",
     [["count_doors_left", 3]]),
    # "don't cross" is no crossing; "where the other one crosses it" is the crossing
    ("leave the room, don't cross into the office opposite, go left",
     [["exit_room"], ["turn_left"]]),
    ("go up to where the other one crosses it and turn left there",
     [["count_halls_left", 1]]),
    # asking the way is going there
    ("how do I get to the lab?", [["go_to_location", "lab"]]),
    ("which way to the kitchen", [["go_to_location", "kitchen"]]),
]  # fmt: skip


@pytest.mark.parametrize(("text", "rcl"), CASES, ids=[c[0][:48] for c in CASES])
def test_what_people_mean(text: str, rcl: list) -> None:
    result = parse(text)
    assert queue_to_json(result.rcl) == rcl
    assert result.understood and result.unknown == (), result.unknown


def test_courtesy_alone_is_neither_a_step_nor_a_question() -> None:
    thanks = ("Thank you very much.", "cheers pal", "Thanks, that was lovely.", "Thank you love.")
    for text in thanks:
        got = parse(text)
        assert got.courtesy and not got.rcl and got.unknown == (), text
    moon = parse("go forward and moonwalk")  # an unknown word where a verb goes is asked
    assert moon.unknown == ("moonwalk",) and not moon.courtesy


@pytest.mark.parametrize(
    "text",
    [
        "Ladies and gentlemen, our robot now takes the second left!",
        "Okay folks, take the second left.",
        "Take the second left, sweetheart.",
        "Right, everyone: take the second left.",
    ],
)
def test_the_people_spoken_to_are_no_question(text: str) -> None:
    result = parse(text)
    assert queue_to_json(result.rcl) == [["count_left", 2]]
    assert result.understood and result.unknown == (), result.unknown


def test_a_landmark_named_but_unknown_is_never_dropped_silently() -> None:
    got = parse("take the first left after the bathroom")
    assert got.rcl and (got.unknown or not got.understood)


@pytest.mark.parametrize(
    ("text", "rcl", "said_back"),
    [  # the route decides without the landmark: it is said back, not asked about
        ("it's the third door on your left, just past the fern", [["count_doors_left", 3]],
         ("the fern",)),
        ("walk by the laundry on your right and take the next door on the left",
         [["pass_right", 1], ["count_doors_left", 1]], ("the laundry",)),
        ("go past the gym and the sauna, then the last room on the right",
         [["last_right", 1]], ("the gym", "the sauna")),
        ("the second door on the left after the sofa", [["count_doors_left", 2]],
         ("the sofa",)),  # furniture by the wall is no opening and no place
        ("take the second left past the bench", [["count_left", 2]], ("the bench",)),
        ("go past the kitchen and the sofa on your right, then the next door on the right",
         [["pass_things_right", 1], ["count_doors_right", 1]],
         ("the kitchen",)),  # the list's side is the kitchen's; the next door after the sofa
        ("walk past the gym and straight over the crossing, then the first door on your left",
         [["cross_junction"], ["count_doors_left", 1]], ("the gym",)),  # counted afresh
    ],
)  # fmt: skip
def test_a_landmark_the_route_does_not_need_is_said_back(text, rcl, said_back) -> None:
    got = parse(text)
    assert queue_to_json(got.rcl) == rcl and got.understood
    assert got.unknown == () and got.landmarks == said_back


def test_a_landmark_the_count_starts_from_is_asked() -> None:
    for text in ("the first door after the fern", "go past the gym and take the next left"):
        got = parse(text)
        assert got.unknown and not got.landmarks, text


def test_people_are_told_from_places() -> None:
    assert parse("take this pen to Miguel").persons == ("miguel",)
    assert parse("Take these glasses to my husband Frank.").persons == ("frank",)
    assert parse("bring this cup to the kitchen").persons == ()


@pytest.mark.parametrize(
    ("answer", "place"),
    [("The kitchen", "kitchen"), ("he's in the kitchen", "kitchen"),
     ("Miguel is at the reception", "reception"), ("the second door on the left", None),
     ("she's inside the lab", "lab"), ("he is usually near the kitchen", "kitchen")],
)  # fmt: skip
def test_a_short_answer_names_a_place(answer: str, place: str | None) -> None:
    assert place_answer(answer, person="miguel") == place


def test_a_named_mention_with_more_route_after_it_is_not_entered() -> None:
    text = "Up the hall. There's a door on your left, the den. Take the next one."
    rcl = queue_to_json(parse(text).rcl)
    assert ["count_doors_left", 1] not in rcl and rcl[-1] == ["count_doors_left", 2]

<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.environment" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="343.0" y="60.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="461.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="1535.0" y="60.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="1688.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1173.0" y="60.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1340.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="436.0" y="280.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="575.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="1278.0" y="280.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="1431.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="148.0" y="280.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="273.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="1632.0" y="280.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="1736.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="1628.0" y="500.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="1767.0" y="500.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="1944.0" y="500.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="2097.0" y="500.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="2288.0" y="500.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="2413.0" y="500.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="1678.0" y="720.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="1810.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="2213.0" y="720.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="2324.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="2463.0" y="720.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="2595.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="768.0" y="720.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="879.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="68.0" y="1168.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="495.0" y="1168.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="179.0" y="1168.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="283.0" y="1168.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="1058.0" y="940.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="1169.0" y="940.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="489.0" y="390.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="336.0" y="390.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="694.0" y="390.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="1181.0" y="390.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="840.0" y="390.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="618.0" y="170.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="986.0" y="390.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="148.0" y="390.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="2246.0" y="390.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="1888.0" y="390.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="1548.0" y="610.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="2619.0" y="610.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="1379.0" y="390.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="2256.0" y="610.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="1921.0" y="610.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="2399.0" y="390.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="1678.0" y="830.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="1693.0" y="390.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="108.0" y="1278.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="908.0" y="830.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="908.0" y="1050.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="163.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="166.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="498.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="504.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1281.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="504.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="504.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="504.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="498.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="166.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="163.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="504.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="510.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1437.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2327.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="690.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="690.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="690.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="690.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="351.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="351.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1355.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1346.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="348.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="351.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="451.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="448.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="354.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="351.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="351.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="351.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="690.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="690.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="690.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="690.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2327.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="351.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="342.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1176.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1188.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="351.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="360.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="587.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="590.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1179.4285714285713" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="195.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="195.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="739.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="739.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="706.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="709.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="288.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="282.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="700.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="709.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2339.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="870.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="870.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="870.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="870.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="709.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="709.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1446.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1443.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="718.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="709.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="709.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="706.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="739.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="739.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="195.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="195.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1179.4285714285713" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1188.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="709.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="700.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="282.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="288.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="709.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="709.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="870.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="870.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="870.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="870.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2339.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="709.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="712.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1285.8" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1295.4" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1208.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1196.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="288.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="294.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1184.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1196.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2351.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1500.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1500.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="1500.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="1500.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1196.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1196.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1703.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1709.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1135.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1135.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="1135.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="1135.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1198.4" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1196.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1189.7142857142858" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1090.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1090.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="940.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="940.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1193.6" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1196.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1196.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1208.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1295.4" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1196.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1184.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="294.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="288.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1196.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1196.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1500.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1500.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1500.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1500.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2351.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1196.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1188.8" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="870.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="870.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="1020.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="1020.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1547.6" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1550.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1196.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1203.2" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1205.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1205.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="1205.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="1205.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1364.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1355.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1290.6" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="867.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="855.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="288.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="288.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="843.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="855.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2343.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="940.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="940.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="855.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="855.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="476.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="476.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="305.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="305.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="759.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="759.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="852.6" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="855.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1538.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="265.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="265.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="749.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="749.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="847.8" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="855.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="855.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="867.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1290.6" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="855.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="843.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="288.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="288.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="855.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="855.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="940.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="940.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="940.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="940.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2343.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="855.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="857.4" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="769.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="769.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="375.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="375.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="358.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="358.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="855.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="862.2" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="779.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="779.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="835.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="835.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1703.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1703.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1446.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1446.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="636.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="633.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2331.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="800.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="800.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="800.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="800.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="681.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="681.0" y="382.0" curvePoint="false"/>
 <arcpath id="008" x="423.0" y="326.0" curvePoint="false"/>
 <arcpath id="009" x="423.0" y="272.0" curvePoint="false"/>
 <arcpath id="010" x="630.0" y="216.0" curvePoint="false"/>
 <arcpath id="011" x="633.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1355.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1352.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="630.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="633.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1542.8" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="636.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="633.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="633.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="636.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1446.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="633.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="630.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="423.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="423.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="681.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="681.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="800.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="800.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="800.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="800.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="2331.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="633.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="624.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1182.857142857143" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1188.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="633.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="642.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1697.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1703.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1446.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1449.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1013.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1001.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2347.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1055.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1055.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="1055.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="1055.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1001.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1001.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="590.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="593.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="995.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1001.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1186.2857142857142" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="975.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="975.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="799.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="799.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1007.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1001.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1001.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1013.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1449.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1001.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1001.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1055.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1055.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1055.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1055.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2347.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1001.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="989.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="454.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="451.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1001.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1001.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="789.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="789.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="905.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="905.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1358.0" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1355.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2335.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="835.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="835.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="835.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="835.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="163.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="163.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="163.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="160.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="160.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="163.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="163.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="163.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="835.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="835.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="835.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="835.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2335.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="163.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="166.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="276.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="288.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2228.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2228.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2995.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2995.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="2603.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="2603.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="2261.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="2261.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1305.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2258.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2261.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2261.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2261.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2603.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="2995.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="2995.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2228.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2228.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2261.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2264.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1455.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1705.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2965.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2965.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="2573.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="2573.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1909.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1903.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1196.5714285714287" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2030.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2030.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2030.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2030.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1909.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1903.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2112.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2112.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="1903.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="1903.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1647.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1650.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1897.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1903.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1909.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2573.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2573.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="2965.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="2965.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1705.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1693.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1909.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="2030.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="2030.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="2030.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="2030.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1196.5714285714287" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1188.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1897.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1959.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1959.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1903.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1751.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1751.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1681.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1563.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1563.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1193.142857142857" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1355.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1355.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="1609.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="1609.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1366.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1366.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="1545.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="1545.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="1551.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="1563.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2112.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2106.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1575.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1563.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1637.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1557.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1563.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1563.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1563.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1681.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1563.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1551.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="1366.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="1366.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="1609.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="1609.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="1355.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="1355.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="1193.142857142857" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="1188.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1563.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1569.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1953.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1959.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1563.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1563.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1776.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1782.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1700.2" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2634.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2634.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1188.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1200.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2160.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2160.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2160.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2160.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="2223.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="2223.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="2563.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="2563.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="2646.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="2634.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2112.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2118.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2628.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2634.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2303.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2306.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2634.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2634.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2634.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2634.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1700.2" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2634.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2646.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2563.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2563.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="2223.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="2223.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2160.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2160.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="2160.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="2160.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="1200.0" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="1188.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2634.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2622.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1965.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1959.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2634.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2640.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2431.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2428.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1685.8" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1908.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1908.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="1585.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="1585.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1388.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1394.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1552.4" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1425.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1425.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="1619.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="1619.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1388.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1394.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1782.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1782.0" y="492.0" curvePoint="false"/>
 <arcpath id="002" x="1400.0" y="436.0" curvePoint="false"/>
 <arcpath id="003" x="1394.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1647.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1644.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1394.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1394.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1394.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1388.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1585.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1585.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="1908.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="1908.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="1685.8" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="1693.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1394.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1388.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1619.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1619.0" y="272.0" curvePoint="false"/>
 <arcpath id="004" x="1425.0" y="216.0" curvePoint="false"/>
 <arcpath id="005" x="1425.0" y="162.0" curvePoint="false"/>
 <arcpath id="006" x="1552.4" y="106.0" curvePoint="false"/>
 <arcpath id="007" x="1550.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1394.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1394.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1643.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1643.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1394.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1400.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1745.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1751.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1695.4" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2271.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2271.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1562.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2115.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2115.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="2115.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="2115.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="2213.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="2213.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="2275.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="2275.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="2283.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="2271.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1782.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1788.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2265.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2271.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1959.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1959.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2271.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2271.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2271.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2271.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1695.4" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2271.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2283.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2275.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2275.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="2213.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="2213.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="2115.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="2115.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="2115.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="2115.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="1562.0" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="1550.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2271.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2259.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1649.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1643.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2271.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2277.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2112.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2112.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1690.6" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1936.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1936.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1557.2" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1955.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1955.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="1955.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="1955.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="1836.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="1836.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="1931.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="1931.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="1936.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="1936.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1782.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1782.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1930.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1936.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2303.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2300.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1942.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1936.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1936.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1936.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1690.6" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1936.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1936.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1931.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1931.0" y="492.0" curvePoint="false"/>
 <arcpath id="004" x="1836.0" y="436.0" curvePoint="false"/>
 <arcpath id="005" x="1836.0" y="382.0" curvePoint="false"/>
 <arcpath id="006" x="1955.0" y="326.0" curvePoint="false"/>
 <arcpath id="007" x="1955.0" y="272.0" curvePoint="false"/>
 <arcpath id="008" x="1955.0" y="216.0" curvePoint="false"/>
 <arcpath id="009" x="1955.0" y="162.0" curvePoint="false"/>
 <arcpath id="010" x="1557.2" y="106.0" curvePoint="false"/>
 <arcpath id="011" x="1550.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1936.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1924.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="1643.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="1643.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1936.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1948.0" y="602.0" curvePoint="false"/>
 <arcpath id="002" x="2425.0" y="546.0" curvePoint="false"/>
 <arcpath id="003" x="2428.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1751.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1757.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2414.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2414.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2478.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2478.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="3015.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="3015.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="2623.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="2623.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="2417.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="2414.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2414.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2414.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1757.0" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1751.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2414.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2411.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2613.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2613.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="3005.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="3005.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="2610.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="2610.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2342.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1702.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="288.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="300.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2233.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2233.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="2583.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="2583.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="2975.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="2975.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="2030.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="2030.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1696.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1693.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="1693.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1684.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1702.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="2342.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1696.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="2030.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="2030.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="2975.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="2975.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="2583.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="2583.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="2233.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="2233.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="300.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="288.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1690.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1825.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1825.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1300.2" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1708.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1708.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="783.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="783.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="765.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="765.0" y="602.0" curvePoint="false"/>
 <arcpath id="004" x="765.0" y="546.0" curvePoint="false"/>
 <arcpath id="005" x="765.0" y="492.0" curvePoint="false"/>
 <arcpath id="006" x="1705.0" y="436.0" curvePoint="false"/>
 <arcpath id="007" x="1708.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1708.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1708.0" y="382.0" curvePoint="false"/>
 <arcpath id="002" x="1300.2" y="326.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1708.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1711.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2593.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2593.0" y="546.0" curvePoint="false"/>
 <arcpath id="004" x="2985.0" y="602.0" curvePoint="false"/>
 <arcpath id="005" x="2985.0" y="656.0" curvePoint="false"/>
 <arcpath id="006" x="894.0" y="712.0" curvePoint="false"/>
 <arcpath id="007" x="894.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="117.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="1293.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="298.0" y="1183.0" curvePoint="false"/>
 <arcpath id="001" x="298.0" y="1214.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="1270.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="1293.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="1293.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="1270.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="1214.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="1293.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="1270.0" curvePoint="false"/>
 <arcpath id="002" x="194.0" y="1214.0" curvePoint="false"/>
 <arcpath id="003" x="194.0" y="1183.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2339.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2336.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="923.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="923.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1073.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1073.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="920.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="923.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="923.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="923.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="2336.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="2339.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="923.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="926.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1184.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1184.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1184.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1184.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="926.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="923.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="923.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="920.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="1073.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="1073.0" y="955.0" curvePoint="false"/>
</arc>
</net>
</pnml>

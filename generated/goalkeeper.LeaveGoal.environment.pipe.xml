<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.environment" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="374.0" y="60.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="492.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="1612.0" y="60.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="1765.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="916.0" y="60.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1083.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="68.0" y="60.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="207.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="1278.0" y="60.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="1431.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="638.0" y="60.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="763.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="2196.0" y="60.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="2300.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="2432.0" y="60.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="2571.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="3030.0" y="60.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="3183.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="3364.0" y="60.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="3489.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="2738.0" y="60.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="2870.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="1946.0" y="60.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="2057.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="4142.0" y="60.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="4274.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="3642.0" y="60.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="3753.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="68.0" y="288.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="495.0" y="288.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="179.0" y="288.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="283.0" y="288.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="3892.0" y="60.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="4003.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="1006.0" y="170.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="108.0" y="170.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="1389.0" y="170.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="1201.0" y="170.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="456.0" y="170.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="602.0" y="170.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="261.0" y="170.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="818.0" y="170.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="1535.0" y="170.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="2909.0" y="170.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="2183.0" y="170.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="3572.0" y="170.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="1869.0" y="170.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="2546.0" y="170.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="3237.0" y="170.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="4241.0" y="170.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="1688.0" y="170.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="3921.0" y="170.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="108.0" y="398.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="4067.0" y="170.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="4401.0" y="170.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="653.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="656.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1015.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1021.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1285.8" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1021.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1021.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1021.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1015.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="656.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="653.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1021.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1027.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1446.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2060.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="135.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1098.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1089.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="80.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="111.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="135.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2060.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="919.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="219.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="222.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="932.7142857142857" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1398.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1404.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="778.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="784.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1392.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1404.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2078.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1416.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1404.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1446.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1452.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1410.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1404.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1404.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1398.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="932.7142857142857" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1404.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1392.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="784.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="778.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1404.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1416.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2078.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1404.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1404.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1295.4" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1290.6" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1216.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1216.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="778.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="778.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1204.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1216.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2075.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1228.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1216.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1780.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1786.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1224.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1216.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="929.2857142857143" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1208.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1216.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1216.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1216.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1290.6" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1216.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1204.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="778.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="778.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1216.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1228.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2075.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1216.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1220.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1624.6" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1627.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1216.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1212.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1107.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1098.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1281.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="471.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="778.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="766.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="467.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2066.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="483.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="507.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="507.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="463.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1627.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1615.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="475.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="471.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1281.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="467.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="766.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="778.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="483.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2066.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="459.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="389.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="389.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="479.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1774.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1780.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1446.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1440.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="614.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="617.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2069.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="629.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="617.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1098.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1101.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="609.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="617.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1627.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1619.8" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="619.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="617.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="617.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="614.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1440.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="617.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="629.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2069.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="617.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="605.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="925.8571428571429" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="617.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="624.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1780.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1780.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1446.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1434.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="283.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="276.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2063.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="288.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="276.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="222.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="225.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="268.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="276.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="922.4285714285714" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="273.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="276.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="276.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="283.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1434.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="276.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="288.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2063.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="276.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="264.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="86.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="276.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="278.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1095.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1098.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2072.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="839.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="833.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="653.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="650.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="827.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="833.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="833.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="839.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2072.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="833.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="833.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="772.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="778.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1961.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1961.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1556.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1550.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1300.2" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1544.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1550.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1556.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1961.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1961.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1550.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1550.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1458.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1446.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2753.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2757.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2926.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2924.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="939.5714285714286" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2912.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2924.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3198.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3201.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2936.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2924.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2211.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2214.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2916.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2924.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2924.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2926.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2757.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2753.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2924.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2912.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="939.5714285714286" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2924.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2931.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3048.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2924.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2921.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2315.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2315.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2753.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2749.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2200.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2198.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="936.1428571428571" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2186.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2198.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3198.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3189.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2210.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2198.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2447.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2444.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2190.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2198.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2200.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2749.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2753.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2186.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="936.1428571428571" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2205.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3036.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2198.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2195.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2583.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2586.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2753.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2765.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3579.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3587.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="943.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3575.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3587.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3198.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3207.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3589.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3587.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3379.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3382.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3594.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3587.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3587.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3579.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2765.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2753.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3587.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3575.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="943.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3587.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3584.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3054.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3587.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3599.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3507.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3504.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2753.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2745.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1896.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1884.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1627.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1629.4" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1872.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1884.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2586.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2577.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1891.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1884.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2211.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2208.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1876.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1884.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1884.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1896.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2745.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2753.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1884.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1872.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1629.4" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1627.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1884.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1886.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2438.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2447.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1884.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1881.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2309.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2315.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2753.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2753.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2563.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2561.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1627.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1634.2" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2549.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2561.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2586.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2589.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2558.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2561.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3045.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3042.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2568.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2561.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2561.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2563.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2753.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2753.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2561.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2549.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1634.2" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1627.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2561.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2553.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2450.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2447.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2561.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2573.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3195.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3198.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2753.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2761.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3254.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3252.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1627.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1639.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3240.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3252.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2586.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2595.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3249.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3252.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3379.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3376.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3259.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3252.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3252.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3254.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2761.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2753.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3252.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3240.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1639.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1627.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3252.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3244.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2456.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2447.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3252.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3264.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3501.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3504.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2315.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2321.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4250.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4256.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4157.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4157.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4256.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4256.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4256.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4250.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2321.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2315.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4256.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4262.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4289.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4289.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2081.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1700.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1703.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="778.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="790.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1694.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1703.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2753.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2741.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1706.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1703.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1703.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1700.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2081.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1703.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1694.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="790.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="778.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1703.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1712.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2885.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2885.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1293.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1305.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3930.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3936.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3657.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3657.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3936.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3936.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3936.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3930.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1305.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1293.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3936.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3942.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3768.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3768.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="117.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="298.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="298.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="194.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="194.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2072.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2084.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4076.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4082.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3907.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3904.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4082.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4082.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4082.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4076.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2084.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2072.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4082.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4088.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4015.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4018.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4018.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4021.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4419.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4416.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4416.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4413.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3910.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3907.0" y="75.0" curvePoint="false"/>
</arc>
</net>
</pnml>

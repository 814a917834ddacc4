<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.environment" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="68.0" y="60.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="186.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="916.0" y="60.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="1069.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1584.0" y="60.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1751.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="610.0" y="60.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="749.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="1250.0" y="60.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="1403.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="332.0" y="60.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="457.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInGoal">
 <graphics><position x="2740.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInGoal">
 <graphics><position x="2893.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInCloseGoal">
 <graphics><position x="1946.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInCloseGoal">
 <graphics><position x="2134.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPenaltyArea">
 <graphics><position x="3074.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPenaltyArea">
 <graphics><position x="3276.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInOffGoal">
 <graphics><position x="3506.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInOffGoal">
 <graphics><position x="3680.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="2350.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="2531.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="4230.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="4390.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="4578.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPosition">
 <graphics><position x="4759.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="3882.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKStopped">
 <graphics><position x="4042.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameStart">
 <graphics><position x="68.0" y="288.0"/></graphics>
 <name><value>predicate.Keeper.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameStart">
 <graphics><position x="642.0" y="288.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="228.0" y="288.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="381.0" y="288.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="4968.0" y="60.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="5128.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="5608.0" y="60.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="5761.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefOpen">
 <graphics><position x="5316.0" y="60.0"/></graphics>
 <name><value>predicate.Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefOpen">
 <graphics><position x="5448.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefNoBall">
 <graphics><position x="6610.0" y="60.0"/></graphics>
 <name><value>predicate.Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefNoBall">
 <graphics><position x="6756.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="5942.0" y="60.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="6095.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefPassing">
 <graphics><position x="6276.0" y="60.0"/></graphics>
 <name><value>predicate.Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefPassing">
 <graphics><position x="6429.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="437.0" y="170.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="1266.0" y="170.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="1614.0" y="170.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="632.0" y="170.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="103.0" y="170.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="820.0" y="170.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="1419.0" y="170.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="249.0" y="170.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="3094.0" y="170.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal">
 <graphics><position x="3680.0" y="170.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal">
 <graphics><position x="2633.0" y="170.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal">
 <graphics><position x="4106.0" y="170.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal">
 <graphics><position x="2221.0" y="170.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="1760.0" y="170.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="3247.0" y="170.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLeavesPosition">
 <graphics><position x="4971.0" y="170.0"/></graphics>
 <name><value>Keeper.GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.BallMovesAwayFromGK">
 <graphics><position x="1036.0" y="170.0"/></graphics>
 <name><value>Keeper.BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKStartsMoving">
 <graphics><position x="4553.0" y="170.0"/></graphics>
 <name><value>Keeper.GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GameEnds">
 <graphics><position x="108.0" y="398.0"/></graphics>
 <name><value>Keeper.GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLosesSightOfBall">
 <graphics><position x="4748.0" y="170.0"/></graphics>
 <name><value>Keeper.GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKSeesBallAgain">
 <graphics><position x="5870.0" y="170.0"/></graphics>
 <name><value>Keeper.GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.AttackerShakesOffMarker">
 <graphics><position x="6469.0" y="170.0"/></graphics>
 <name><value>Back.AttackerShakesOffMarker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkingEndsWithTheAttack">
 <graphics><position x="5396.0" y="170.0"/></graphics>
 <name><value>Back.MarkingEndsWithTheAttack</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PassCollected">
 <graphics><position x="6072.0" y="170.0"/></graphics>
 <name><value>Back.PassCollected</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ThrowReachesDefender">
 <graphics><position x="5647.0" y="170.0"/></graphics>
 <name><value>Back.ThrowReachesDefender</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ChanceToReceiveGone">
 <graphics><position x="5180.0" y="170.0"/></graphics>
 <name><value>Back.ChanceToReceiveGone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderDispossessed">
 <graphics><position x="6246.0" y="170.0"/></graphics>
 <name><value>Back.DefenderDispossessed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.125</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="347.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="350.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="446.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="452.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1265.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1257.8" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="452.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="452.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="452.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="446.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="350.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="347.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="452.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="458.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1406.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1418.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentAttacks" source="NOT_Keeper.GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4403.909090909091" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1288.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1281.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to OpponentAttacks" source="NOT_Back.DefHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6110.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6098.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1293.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1281.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1766.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1766.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1283.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1281.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="625.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="622.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1269.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1281.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_Keeper.GKHasBall" source="OpponentAttacks" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1281.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1288.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4403.909090909091" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_Back.DefHasBall" source="OpponentAttacks" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1281.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1293.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6098.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6110.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1281.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1278.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1593.857142857143" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1599.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1281.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1273.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="761.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="764.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1600.7142857142858" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1631.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="472.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="484.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1617.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentShoots" source="NOT_Keeper.GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4408.272727272727" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1636.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to OpponentShoots" source="NOT_Back.DefHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6110.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6110.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1641.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1418.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1420.4" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1626.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1629.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1631.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1600.7142857142858" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1599.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1617.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="484.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="472.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_Keeper.GKHasBall" source="OpponentShoots" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1636.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4408.272727272727" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_Back.DefHasBall" source="OpponentShoots" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1641.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6110.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6110.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1629.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1621.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1267.4" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1265.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1265.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1262.6" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="647.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="647.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="472.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="472.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="635.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="647.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallReachesCloseGoal" source="NOT_Keeper.GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4397.363636363636" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="659.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="647.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1084.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1084.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="643.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="647.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1587.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="651.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="647.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="647.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="647.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1262.6" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1265.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="647.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="635.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="472.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="472.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_Keeper.GKHasBall" source="BallReachesCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="647.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="659.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4397.363636363636" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="647.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="639.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="923.8" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="647.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="655.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1754.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1766.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1265.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1253.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="126.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="472.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="460.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="114.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallEntersGoal" source="NOT_Keeper.GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4393.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="130.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="201.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="201.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="110.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="919.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="118.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="118.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="126.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1253.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1265.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="118.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="114.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="460.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="472.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_Keeper.GKHasBall" source="BallEntersGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="118.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="130.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4393.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="118.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="106.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="118.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="122.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1078.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1084.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1418.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1410.8" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="832.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="835.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallClearedFromCloseGoal" source="NOT_Keeper.GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4399.545454545455" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="847.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="835.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1766.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1760.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="842.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="835.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="928.6" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="823.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="835.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="835.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="832.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1410.8" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1418.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_Keeper.GKHasBall" source="BallClearedFromCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="835.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="847.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4399.545454545455" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="835.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="837.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1590.4285714285713" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1599.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="835.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="827.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1090.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1084.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1418.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1415.6" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1430.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1434.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallLeavesPenaltyArea" source="NOT_Keeper.GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4406.090909090909" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1442.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1434.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to BallLeavesPenaltyArea" source="NOT_Back.DefHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6110.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6104.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1446.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1434.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="764.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="767.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1426.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1434.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1597.2857142857142" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1434.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1434.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1434.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1430.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1415.6" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1418.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_Keeper.GKHasBall" source="BallLeavesPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1434.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1442.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4406.090909090909" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_Back.DefHasBall" source="BallLeavesPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1434.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1446.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6104.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6110.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1434.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1422.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="628.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="625.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1434.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1438.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1772.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1766.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentRecoversBall" source="NOT_Keeper.GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4395.181818181818" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="270.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="264.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="347.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="344.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="258.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="264.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_Keeper.GKHasBall" source="OpponentRecoversBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="264.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="270.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4395.181818181818" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="264.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="264.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="466.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="472.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to CaughtBallStops" source="Keeper.GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4245.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4242.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3115.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1265.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1272.2" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3103.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3109.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to Keeper.GKHasBall" source="CaughtBallStops" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3115.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4242.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4245.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3109.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3109.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1425.2" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1418.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2365.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2373.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3687.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3695.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1607.5714285714287" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3683.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3695.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3291.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3294.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3707.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3695.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2755.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2758.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3692.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3695.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3695.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3687.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2373.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3695.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3683.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1607.5714285714287" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1599.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3695.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3702.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3092.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3089.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3695.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3697.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2908.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2908.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2365.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2365.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2650.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2648.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1604.142857142857" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2636.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2648.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3291.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3288.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2660.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2648.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInCloseGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1961.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1964.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2640.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2648.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2648.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2650.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2365.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2648.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2636.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1604.142857142857" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1599.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2648.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2655.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3086.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3089.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2648.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2645.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2152.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2149.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2365.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2377.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4113.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4121.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1611.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4109.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4121.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3291.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3300.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4123.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4121.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3521.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3524.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4128.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4121.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4121.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4113.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2377.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4121.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4109.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1611.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1599.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4121.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4118.6" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3098.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3089.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4121.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4133.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3698.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3695.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2365.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2361.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2238.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2236.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="938.2" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2224.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2236.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2149.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2146.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2233.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2236.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2755.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2752.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2243.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2236.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2236.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2238.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2361.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2236.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2224.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="938.2" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2236.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2228.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1958.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1961.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2236.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2248.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2902.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2908.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2365.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2357.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1777.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1775.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="933.4" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1763.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1775.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2149.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2140.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1772.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1775.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3089.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3080.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1782.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1775.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1775.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1777.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2357.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1775.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1763.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="933.4" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1775.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1767.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1952.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1961.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1775.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1787.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3282.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3291.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2365.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2369.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3264.4" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3262.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="931.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="943.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3250.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3262.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2149.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2158.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3259.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3262.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3521.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3518.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3269.2" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3262.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3262.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3264.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2369.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2365.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3262.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3250.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="943.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="931.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3262.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3254.8" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1970.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1961.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3262.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3274.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3692.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3695.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.GKLeavesPosition" source="NOT_Keeper.GKInGoal" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2908.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2914.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4980.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4986.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.GKLeavesPosition" source="Keeper.GKInPosition" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4593.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4593.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4986.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4986.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInGoal" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4986.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4980.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2914.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2908.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInPosition" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4986.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4992.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4774.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4774.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallMovesAwayFromGK" source="NOT_Keeper.GKHasBall" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4401.727272727273" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1060.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1051.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to Keeper.BallMovesAwayFromGK" source="NOT_BallStopped" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="472.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="478.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1042.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1051.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallMovesAwayFromGK" source="Keeper.GKClose2Ball" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2365.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2353.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1048.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1051.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKHasBall" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1051.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1060.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4401.727272727273" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_BallStopped" source="Keeper.BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1051.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1042.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="478.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="472.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKClose2Ball" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1051.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1054.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2546.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2546.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to Keeper.GKStartsMoving" source="BallMoving2Goal" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1265.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1277.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4562.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4568.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStopped to Keeper.GKStartsMoving" source="Keeper.GKStopped" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3897.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3897.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4568.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4568.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStartsMoving to BallMoving2Goal" source="Keeper.GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4568.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4562.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1277.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1265.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStartsMoving to NOT_Keeper.GKStopped" source="Keeper.GKStartsMoving" target="NOT_Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4568.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4574.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4057.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4057.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameStart to Keeper.GameEnds" source="Keeper.GameStart" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="117.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GameOver to Keeper.GameEnds" source="NOT_Keeper.GameOver" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="396.0" y="303.0" curvePoint="false"/>
 <arcpath id="001" x="396.0" y="334.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="390.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameEnds to Keeper.GameStart" source="Keeper.GameEnds" target="Keeper.GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameEnds to Keeper.GameOver" source="Keeper.GameEnds" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="390.0" curvePoint="false"/>
 <arcpath id="002" x="243.0" y="334.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="303.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKLosesSightOfBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4410.454545454545" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4757.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4763.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GKLosesSightOfBall" source="Keeper.GKSeeBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4983.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4980.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4763.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4763.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKHasBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4763.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4757.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4410.454545454545" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKSeeBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4763.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="4769.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="5140.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="5143.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKSeesBallAgain" source="NOT_Keeper.GKSeeBall" target="Keeper.GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5143.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5146.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5888.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5885.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeesBallAgain to Keeper.GKSeeBall" source="Keeper.GKSeesBallAgain" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5885.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5882.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4986.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4983.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.AttackerShakesOffMarker" source="Back.DefNoBall" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6625.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6634.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6490.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6484.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.AttackerShakesOffMarker" source="Back.DefMarking" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5623.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5626.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6478.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6484.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.AttackerShakesOffMarker to Back.DefNoBall" source="Back.AttackerShakesOffMarker" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6484.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6490.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6634.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.AttackerShakesOffMarker to NOT_Back.DefMarking" source="Back.AttackerShakesOffMarker" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6484.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6484.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="5779.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="5776.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Back.MarkingEndsWithTheAttack" source="NOT_BallInPenaltyArea" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1766.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1778.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5405.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5411.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.MarkingEndsWithTheAttack" source="Back.DefMarking" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5623.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5620.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5411.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5411.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_BallInPenaltyArea" source="Back.MarkingEndsWithTheAttack" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5411.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5405.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1778.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1766.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_Back.DefMarking" source="Back.MarkingEndsWithTheAttack" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5411.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5417.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="5773.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="5776.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.PassCollected" source="NOT_Back.DefNoBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6771.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6771.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6099.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6087.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.PassCollected" source="NOT_Keeper.GKHasBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4417.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6079.8" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6087.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefPassing to Back.PassCollected" source="Back.DefPassing" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6291.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6291.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6084.6" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6087.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to Back.DefNoBall" source="Back.PassCollected" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6087.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6094.2" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6622.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to Keeper.GKHasBall" source="Back.PassCollected" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6087.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6075.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4248.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4245.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to NOT_Back.DefPassing" source="Back.PassCollected" target="NOT_Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6087.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6089.4" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6444.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6444.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.ThrowReachesDefender" source="NOT_Keeper.GKHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4414.818181818182" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5653.428571428572" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5662.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to Back.ThrowReachesDefender" source="NOT_BallMoving2Goal" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1418.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1430.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5650.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5662.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.ThrowReachesDefender" source="NOT_Back.DefHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6110.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6116.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5667.142857142857" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5662.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefOpen to Back.ThrowReachesDefender" source="Back.DefOpen" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5331.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5334.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5656.857142857143" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5662.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.ThrowReachesDefender" source="Back.DefNoBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6625.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6616.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5670.571428571428" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5662.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Keeper.GKHasBall" source="Back.ThrowReachesDefender" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5662.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5653.428571428572" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4414.818181818182" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_BallMoving2Goal" source="Back.ThrowReachesDefender" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5662.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5650.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1430.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1418.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to Back.DefHasBall" source="Back.ThrowReachesDefender" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5662.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5663.714285714285" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="5954.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="5957.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefOpen" source="Back.ThrowReachesDefender" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5662.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5660.285714285715" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="5466.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="5463.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefNoBall" source="Back.ThrowReachesDefender" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5662.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5674.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6765.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6771.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.ChanceToReceiveGone" source="NOT_Keeper.GKHasBall" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4405.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4412.636363636364" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5189.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5195.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefOpen to Back.ChanceToReceiveGone" source="Back.DefOpen" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5331.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5328.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5195.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5195.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.ChanceToReceiveGone to NOT_Keeper.GKHasBall" source="Back.ChanceToReceiveGone" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5195.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5189.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4412.636363636364" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4405.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ChanceToReceiveGone to NOT_Back.DefOpen" source="Back.ChanceToReceiveGone" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5195.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5201.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="5460.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="5463.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.DefenderDispossessed" source="NOT_Back.DefNoBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6771.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="6777.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6270.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6261.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.DefenderDispossessed" source="Back.DefHasBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5957.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5960.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="6252.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="6261.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderDispossessed to Back.DefNoBall" source="Back.DefenderDispossessed" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6261.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6264.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6628.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderDispossessed to NOT_Back.DefHasBall" source="Back.DefenderDispossessed" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6261.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6258.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="6122.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="6110.0" y="75.0" curvePoint="false"/>
</arc>
</net>
</pnml>

<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.LeaveGoal" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="3215.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="3333.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="1337.0" y="170.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="1490.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1671.0" y="170.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1838.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="2617.0" y="170.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="2756.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="2033.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="2186.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="1883.0" y="830.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="2008.0" y="830.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="183.0" y="170.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="287.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="1031.0" y="170.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="1170.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="697.0" y="170.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="850.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="419.0" y="170.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="544.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="608.0" y="830.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="740.0" y="830.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="268.0" y="1160.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="379.0" y="1160.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="2923.0" y="170.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="3055.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="2367.0" y="170.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="2478.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="68.0" y="1828.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="495.0" y="1828.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="179.0" y="1828.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="283.0" y="1828.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="1088.0" y="830.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="1199.0" y="830.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="5802.0" y="610.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="5431.0" y="940.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="5271.0" y="940.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="4719.0" y="60.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="5434.0" y="60.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="4759.0" y="1710.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="5079.0" y="1490.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="5199.0" y="1270.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="5589.0" y="390.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="5509.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="4914.0" y="390.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="5137.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="5041.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="4879.0" y="610.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="4804.0" y="940.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="3494.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="2360.0" y="280.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="2847.0" y="280.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="2513.0" y="280.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="3153.0" y="280.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="3689.0" y="280.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="3299.0" y="280.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="1678.0" y="940.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="68.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="971.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="1634.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="622.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="308.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="1997.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="1299.0" y="280.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="2993.0" y="280.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="1233.0" y="940.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="2701.0" y="280.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="108.0" y="1938.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="1443.0" y="940.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="1918.0" y="940.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="4130.0" y="720.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="4388.0" y="720.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="4166.0" y="1050.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="3985.0" y="1050.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="5509.0" y="280.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="5589.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="5509.0" y="720.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="4984.0" y="280.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="5095.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="5102.0" y="720.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="5124.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="4879.0" y="500.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="4879.0" y="720.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="4804.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="5333.0" y="1050.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="5079.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="5664.0" y="1380.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="4759.0" y="1600.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1895.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1880.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1880.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1880.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1880.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1880.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1880.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1880.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1880.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="3509.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="3509.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2048.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2060.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3506.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3509.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3509.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3509.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1880.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1880.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1880.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1880.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1880.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1880.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1880.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1880.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1895.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1898.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3509.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3512.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2207.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2201.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="386.8" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1300.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1300.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1411.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1411.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1335.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1335.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1265.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1265.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1265.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1265.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1265.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1265.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1265.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1265.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="2375.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="2375.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1853.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1844.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2372.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2375.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2632.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2629.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2378.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2375.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2375.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2375.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1265.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1265.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1265.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1265.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1265.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1265.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1265.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1265.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1335.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1335.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1411.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1411.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1300.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1300.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="386.8" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2375.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2366.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1684.2857142857142" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2375.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2384.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2768.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2771.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1691.142857142857" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2856.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2862.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2023.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2014.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1405.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1405.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1405.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1405.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1405.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1405.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="2865.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="2862.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="389.2" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1370.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1370.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1421.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1421.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1370.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1370.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1335.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1335.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1335.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1335.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1335.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1335.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1335.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1335.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="2859.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="2862.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2201.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2195.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2868.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2862.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2862.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2856.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1691.142857142857" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2862.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2865.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1405.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1405.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1405.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1405.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1405.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1405.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2014.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2023.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2862.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2859.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1335.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1335.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1335.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1335.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1335.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1335.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1335.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1335.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1370.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1370.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1421.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1421.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1370.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1370.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="389.2" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2862.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2862.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2050.4" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2048.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2048.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2040.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2540.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2528.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2023.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2020.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1475.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1475.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1475.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1475.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1475.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1475.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1475.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1475.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="2531.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="2528.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="382.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1125.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1125.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1125.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1125.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="970.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="970.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="970.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="970.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="860.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="860.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="930.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="930.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="930.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="930.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="2525.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="2528.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1505.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1499.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2522.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2528.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1687.7142857142858" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2528.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2528.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2528.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2540.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2040.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2048.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2528.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2531.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1475.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1475.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1475.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1475.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1475.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1475.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1475.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1475.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2020.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2023.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2528.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2525.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="930.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="930.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="930.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="930.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="860.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="860.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="970.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="970.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="970.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="970.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1125.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1125.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1125.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1125.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="382.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2528.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2516.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1354.4" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1352.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2528.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2534.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1850.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1853.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2048.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2055.2" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3168.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3168.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2023.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2026.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="1625.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="1625.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="1625.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="1625.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="1625.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="1625.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="1625.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="1625.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="3165.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="3168.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="396.4" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1580.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1624.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1624.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1790.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1790.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1790.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1790.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1790.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1790.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1790.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1790.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1790.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1790.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="3171.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="3168.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3348.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3348.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3180.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3168.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1352.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1359.2" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3156.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3168.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3168.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3168.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2055.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2048.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3168.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3165.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1625.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1625.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1625.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1625.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1625.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1625.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1625.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1625.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2026.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2023.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3168.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3171.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1790.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1790.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1790.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1790.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1790.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1790.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1790.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1790.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1790.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1790.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1624.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1624.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1580.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1580.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="396.4" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3168.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3174.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3230.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3230.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3168.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3162.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2201.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2213.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3716.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3704.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="401.2" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1715.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1715.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1863.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1863.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="2158.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="2158.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1950.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1950.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1950.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1950.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1950.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1950.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1950.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1950.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="3704.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="3704.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1853.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1862.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3710.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3704.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1352.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1364.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3692.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3704.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3704.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3716.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2213.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2201.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3704.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3704.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1950.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1950.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1950.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1950.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1950.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1950.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1950.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1950.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="2158.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="2158.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1863.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1863.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1715.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1715.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="401.2" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3704.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3704.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1698.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3704.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3698.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1511.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2201.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2201.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3314.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="394.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1510.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1510.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1614.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1614.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="1750.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="1750.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="1750.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="1750.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="1750.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="1750.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="1750.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="1750.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="1750.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="1750.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="3314.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="3314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2771.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2774.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3326.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1694.5714285714287" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3302.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3314.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2201.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2201.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3314.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1750.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1750.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="1750.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="1750.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="1750.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="1750.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="1750.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="1750.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="1750.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="1750.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="1614.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="1614.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="1510.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="1510.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="394.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3320.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2635.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2632.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3308.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1856.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1853.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="398.8" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1675.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1675.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1693.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1693.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1898.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1898.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1690.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1693.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1675.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1675.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="398.8" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1696.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="2026.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="2023.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="283.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="274.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="016" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="017" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2048.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2036.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="80.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="274.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="283.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="86.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2189.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2201.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="617.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="530.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="530.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="530.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="530.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="530.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="530.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="530.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="530.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="986.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="986.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1677.4285714285713" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="998.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="986.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="865.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="862.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="992.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="986.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="198.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="201.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="974.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="986.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="986.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="986.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="530.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="530.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="530.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="530.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="530.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="530.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="530.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="530.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="617.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="986.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="998.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1677.4285714285713" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="986.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="986.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="709.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="712.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="986.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="980.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="302.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="302.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="623.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="640.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="640.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="640.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="640.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="640.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="640.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="640.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="640.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="1649.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="1649.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1680.857142857143" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1661.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1649.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="865.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="868.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1643.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1649.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1046.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1049.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1649.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1649.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1649.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1649.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="640.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="640.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="640.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="640.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="640.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="640.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="640.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="640.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="623.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1649.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1661.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1680.857142857143" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1649.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1637.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="715.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="712.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1649.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1655.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1188.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1185.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="614.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="490.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="490.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="490.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="490.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="490.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="490.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="490.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="490.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="637.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="637.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1674.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="649.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="637.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="865.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="856.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="643.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="637.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="434.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="431.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="625.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="637.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="637.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="637.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="490.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="490.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="490.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="490.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="490.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="490.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="490.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="490.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="614.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="637.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="649.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1674.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="637.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="637.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="703.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="712.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="637.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="631.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="556.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="559.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="611.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="410.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="410.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="410.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="410.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="410.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="410.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="410.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="410.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="323.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="323.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1352.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1340.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="335.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1185.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1176.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="329.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="198.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="195.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="311.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="323.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="410.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="410.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="410.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="410.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="410.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="410.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="410.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="410.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="611.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="335.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1340.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1352.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="323.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1037.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1046.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="317.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="296.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="302.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="626.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="680.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="680.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="680.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="680.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="680.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="680.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="680.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="680.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="2012.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="2012.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1352.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1349.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2024.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2012.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1185.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1194.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2018.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2012.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="712.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="721.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2000.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2012.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2012.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2012.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="680.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="680.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="680.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="680.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="680.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="680.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="680.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="680.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="626.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2012.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2024.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1349.6" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1352.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2012.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2012.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1055.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1046.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2012.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2006.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="874.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="865.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="620.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="570.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="570.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="570.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="570.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="570.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="570.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="570.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="570.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="1314.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="1314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1352.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1344.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1326.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1185.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1182.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1320.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="434.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="437.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1302.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1314.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1314.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="570.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="570.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="570.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="570.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="570.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="570.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="570.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="570.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="620.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1326.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1344.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1352.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1314.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1043.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1046.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1314.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1308.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="562.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="559.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="302.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="308.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3002.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3008.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2938.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2938.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3008.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3008.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3008.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3002.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="308.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="302.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3008.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3014.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3070.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3070.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="384.4" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1230.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1230.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1248.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1248.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2023.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2020.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1254.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1248.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="626.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1242.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1248.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1248.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1248.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1230.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1230.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="384.4" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1248.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1254.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="2020.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="2023.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1248.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1248.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="761.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="755.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2048.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2045.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2710.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2716.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2382.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2382.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2716.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2716.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2716.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2710.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2045.6" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2048.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2716.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2722.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2493.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2493.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="1874.0" curvePoint="false"/>
 <arcpath id="002" x="117.0" y="1930.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="1953.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="298.0" y="1843.0" curvePoint="false"/>
 <arcpath id="001" x="298.0" y="1874.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="1930.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="1953.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="1953.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="1930.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="1874.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="1953.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="1930.0" curvePoint="false"/>
 <arcpath id="002" x="194.0" y="1874.0" curvePoint="false"/>
 <arcpath id="003" x="194.0" y="1843.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="391.6" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="1440.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="1440.0" y="1042.0" curvePoint="false"/>
 <arcpath id="004" x="1458.0" y="986.0" curvePoint="false"/>
 <arcpath id="005" x="1458.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1103.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1106.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1455.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1458.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1458.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1458.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1440.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1440.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="391.6" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1458.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1461.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1211.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1214.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1214.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1217.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1936.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1933.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1933.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1930.0" y="932.0" curvePoint="false"/>
 <arcpath id="002" x="1112.0" y="876.0" curvePoint="false"/>
 <arcpath id="003" x="1103.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5817.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="5811.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="4145.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="4145.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1103.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1100.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="4151.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="4145.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="755.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="752.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="4145.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="4145.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4145.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4145.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="5811.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="5817.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4145.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4151.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1100.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1103.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4145.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4139.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="629.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5817.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="5817.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="4403.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1103.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1106.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="4397.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2023.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2032.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="4409.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4403.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="5817.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="5817.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4397.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1106.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1103.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4403.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="1901.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="1898.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5446.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="5443.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="4184.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="4181.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1103.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1100.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="785.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="785.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="4178.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="4181.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="283.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="286.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="4178.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="4181.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4181.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4184.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="5443.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="5446.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4181.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4178.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="785.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="785.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="1100.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="1103.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4181.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4184.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="406.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5286.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="5280.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="4006.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="4000.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1103.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1094.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="735.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="735.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="4000.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="4000.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="620.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="605.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="605.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="3994.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="4000.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="403.6" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="4003.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="4000.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4000.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4006.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="5280.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="5286.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4000.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4000.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="735.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="735.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="1094.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="1103.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4000.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="3994.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="605.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="605.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="620.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4000.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="3997.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="280.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="283.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5449.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5449.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="5391.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="5391.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="5524.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="5524.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="755.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="758.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="5315.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="5315.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="5392.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="5392.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="5308.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="5308.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="5271.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="5271.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="5521.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="5524.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5524.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5527.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="5604.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="5604.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5524.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5521.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="5271.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="5271.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="5308.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="5308.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="5392.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="5392.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="5315.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="5315.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="758.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="755.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5604.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="5604.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="5604.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="5604.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5604.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="5607.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="5817.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="5817.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5604.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="5601.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="5524.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="5524.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5817.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="5823.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="5527.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="5524.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5524.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="5524.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="5521.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="5524.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="635.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="5521.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="5524.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5524.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="5527.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="5621.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="5621.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="5761.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="5761.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="5761.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="5761.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="5551.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="5551.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="5223.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="5214.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5524.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="5521.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="635.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5449.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="5443.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4911.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4911.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="4999.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="4999.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="632.0" y="822.0" curvePoint="false"/>
 <arcpath id="002" x="5351.0" y="766.0" curvePoint="false"/>
 <arcpath id="003" x="5351.0" y="712.0" curvePoint="false"/>
 <arcpath id="004" x="5402.0" y="656.0" curvePoint="false"/>
 <arcpath id="005" x="5402.0" y="602.0" curvePoint="false"/>
 <arcpath id="006" x="5351.0" y="546.0" curvePoint="false"/>
 <arcpath id="007" x="5351.0" y="492.0" curvePoint="false"/>
 <arcpath id="008" x="5351.0" y="436.0" curvePoint="false"/>
 <arcpath id="009" x="5351.0" y="382.0" curvePoint="false"/>
 <arcpath id="010" x="5002.0" y="326.0" curvePoint="false"/>
 <arcpath id="011" x="4999.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4999.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4996.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="4929.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="4929.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4999.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="5002.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="5351.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="5351.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="5351.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="5351.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="5402.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="5402.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="5351.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="5351.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="632.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4929.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4932.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="5110.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="5110.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5110.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="5110.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="5152.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="5152.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5152.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="5152.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="5117.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="5117.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5117.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="5120.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="5036.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="5036.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="5446.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="5446.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5117.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="5114.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="4841.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="4841.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="5056.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="5056.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5446.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="5449.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5145.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5139.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5056.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="5056.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5139.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5139.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="755.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="749.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="130.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="130.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="5133.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="5139.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5139.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5139.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5161.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5161.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="5205.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="5214.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5139.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5133.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="130.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="130.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="749.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="755.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4929.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="4926.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="4894.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="4894.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4894.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="4894.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="4894.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="4894.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4894.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="4894.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="4894.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="4894.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4894.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4897.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="4981.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="4981.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="5286.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="5286.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4894.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="4891.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="4801.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="4801.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="4819.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="4819.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5286.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="5286.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="4822.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="4819.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4819.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="4816.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="4816.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="4819.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="283.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="292.0" y="1152.0" curvePoint="false"/>
 <arcpath id="002" x="4816.0" y="1096.0" curvePoint="false"/>
 <arcpath id="003" x="4819.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4819.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4822.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5231.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5231.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="5211.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="5214.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4819.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4816.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="292.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="283.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5286.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="5292.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5354.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5348.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4819.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="4822.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5348.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5348.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="755.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="755.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="350.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="350.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="5342.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="5348.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5348.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5348.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5311.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5311.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="5217.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="5214.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5348.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5342.0" y="1042.0" curvePoint="false"/>
 <arcpath id="002" x="350.0" y="986.0" curvePoint="false"/>
 <arcpath id="003" x="350.0" y="932.0" curvePoint="false"/>
 <arcpath id="004" x="755.0" y="876.0" curvePoint="false"/>
 <arcpath id="005" x="755.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5214.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5211.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="5097.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="5094.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="283.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="283.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="265.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="265.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="5091.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="5094.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5094.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5094.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5094.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5094.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5094.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5091.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="265.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="265.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="283.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="283.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5214.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5217.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="5679.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="5679.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="394.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="394.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1010.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1010.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="5673.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="5679.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5679.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5685.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="6015.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="6015.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="6015.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="6015.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="6015.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="6015.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="6015.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="6015.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="6015.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="6015.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="6015.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="6015.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="6015.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="6015.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="6015.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="6015.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="6015.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="6015.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="6015.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="6015.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="6015.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="6015.0" y="162.0" curvePoint="false"/>
 <arcpath id="024" x="5455.0" y="106.0" curvePoint="false"/>
 <arcpath id="025" x="5449.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5679.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5673.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="1010.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="1010.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="394.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="394.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5094.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5094.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4777.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4774.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4734.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4734.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="4716.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="4716.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="4716.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="4716.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="4716.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="4716.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="4716.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="4716.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="4716.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="4716.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="4716.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="4716.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="4716.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="4716.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="4716.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="4716.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="4716.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="4716.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="4716.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="4716.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="4716.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="4716.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="4716.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="4716.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="4716.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="4716.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="4771.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="4774.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to plan.done" source="LeaveGoal.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4774.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4774.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4774.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4774.0" y="1725.0" curvePoint="false"/>
</arc>
</net>
</pnml>

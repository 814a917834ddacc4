<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.GKTask" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="5038.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="5156.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="2263.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="2416.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="2943.0" y="2590.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="3110.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="4033.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="4172.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="2133.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="2286.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="4263.0" y="2590.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="4388.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="1388.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="1492.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="1624.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="1763.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="2470.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="2623.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="308.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="433.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="2178.0" y="2590.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="2310.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="1573.0" y="2920.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="1684.0" y="2920.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="1723.0" y="2040.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="1855.0" y="2040.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="1458.0" y="5120.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="1569.0" y="5120.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="1893.0" y="170.0"/></graphics>
 <name><value>predicate.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameStart">
 <graphics><position x="68.0" y="5788.0"/></graphics>
 <name><value>predicate.NOT_GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameOver">
 <graphics><position x="1768.0" y="4350.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="1872.0" y="4350.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="3305.0" y="2590.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="3416.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="17462.0" y="2370.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="16937.0" y="2700.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="16042.0" y="2700.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="14317.0" y="2370.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="12963.0" y="1820.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="13737.0" y="1600.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.StopGK">
 <graphics><position x="20485.0" y="4900.0"/></graphics>
 <name><value>action.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKTask">
 <graphics><position x="7442.0" y="60.0"/></graphics>
 <name><value>task.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.begin">
 <graphics><position x="8622.0" y="60.0"/></graphics>
 <name><value>GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="7442.0" y="5670.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.end">
 <graphics><position x="8327.0" y="5450.0"/></graphics>
 <name><value>GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.after.loop">
 <graphics><position x="8327.0" y="4460.0"/></graphics>
 <name><value>GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.loop">
 <graphics><position x="8442.0" y="4130.0"/></graphics>
 <name><value>GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="8622.0" y="390.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKDefend">
 <graphics><position x="9722.0" y="610.0"/></graphics>
 <name><value>task.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.begin">
 <graphics><position x="11127.0" y="610.0"/></graphics>
 <name><value>GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.end">
 <graphics><position x="10832.0" y="3910.0"/></graphics>
 <name><value>GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.GKSeeBall.held">
 <graphics><position x="11002.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="12102.0" y="1050.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="14317.0" y="1050.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="13702.0" y="3690.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="13917.0" y="3470.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="14272.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="14308.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="15667.0" y="1820.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="17357.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="16472.0" y="3250.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="16782.0" y="3030.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="17122.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="16637.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="16437.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="16930.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="17122.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="16227.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="16542.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="14625.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="15242.0" y="1820.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="13987.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="14797.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="13592.0" y="1820.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="14917.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="13592.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="12632.0" y="1820.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="12317.0" y="1600.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="12487.0" y="2150.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="13934.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="13452.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="12877.0" y="1600.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="13167.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="10522.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.Go2HomePosition.running">
 <graphics><position x="9917.0" y="1050.0"/></graphics>
 <name><value>GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.GKHasBall.held">
 <graphics><position x="8880.0" y="390.0"/></graphics>
 <name><value>GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.DistributeBall2Teammates">
 <graphics><position x="17785.0" y="610.0"/></graphics>
 <name><value>task.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.begin">
 <graphics><position x="18995.0" y="610.0"/></graphics>
 <name><value>DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.end">
 <graphics><position x="18655.0" y="3030.0"/></graphics>
 <name><value>DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.KickBall.running">
 <graphics><position x="19280.0" y="830.0"/></graphics>
 <name><value>DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKStop">
 <graphics><position x="19705.0" y="4680.0"/></graphics>
 <name><value>task.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.begin">
 <graphics><position x="20440.0" y="4680.0"/></graphics>
 <name><value>GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.end">
 <graphics><position x="20440.0" y="5230.0"/></graphics>
 <name><value>GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.StopGK.running">
 <graphics><position x="19745.0" y="4900.0"/></graphics>
 <name><value>GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="4688.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="3567.0" y="2700.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="4808.0" y="2700.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="4061.0" y="2700.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="4958.0" y="1380.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="4348.0" y="1380.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="3423.0" y="1380.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="3873.0" y="2700.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="249.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="2493.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="2821.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="1122.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="808.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="3184.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="1471.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="1188.0" y="2150.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="4964.0" y="2700.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="103.0" y="280.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="1938.0" y="280.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="4568.0" y="2700.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="3720.0" y="2700.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="6460.0" y="2480.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="7111.0" y="2480.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="5968.0" y="2810.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="5787.0" y="2810.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="5724.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="6080.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="5382.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="6867.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="5437.0" y="1930.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="6017.0" y="1710.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="StopGK.GKStopped">
 <graphics><position x="5597.0" y="5010.0"/></graphics>
 <name><value>StopGK.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.NOT_GKHasBall">
 <graphics><position x="8737.0" y="280.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKDefend">
 <graphics><position x="8622.0" y="500.0"/></graphics>
 <name><value>GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.GKSeeBall">
 <graphics><position x="10962.0" y="720.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.call.BallInterception">
 <graphics><position x="11002.0" y="940.0"/></graphics>
 <name><value>GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="14329.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="14520.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="13882.0" y="1710.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="17427.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="17122.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="16902.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="16102.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="16817.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="17174.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="17212.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="16102.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="16227.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="16267.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="16982.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="16472.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="17517.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="16507.0" y="3360.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="14795.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="14542.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="15245.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="14241.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="13127.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="14497.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="14797.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="14917.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="14022.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="13592.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="12402.0" y="1710.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="12632.0" y="1930.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="12832.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="13452.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="14650.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="13913.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="13592.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="13627.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="13202.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="13702.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="14582.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="13702.0" y="3800.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="11202.0" y="720.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.start.Go2HomePosition">
 <graphics><position x="10522.0" y="940.0"/></graphics>
 <name><value>GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.stop.Go2HomePosition">
 <graphics><position x="10442.0" y="1930.0"/></graphics>
 <name><value>GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.finish">
 <graphics><position x="10772.0" y="4020.0"/></graphics>
 <name><value>GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.GKHasBall">
 <graphics><position x="7712.0" y="280.0"/></graphics>
 <name><value>GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.DistributeBall2Teammates">
 <graphics><position x="8810.0" y="500.0"/></graphics>
 <name><value>GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.start.KickBall">
 <graphics><position x="19035.0" y="720.0"/></graphics>
 <name><value>DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="19245.0" y="2810.0"/></graphics>
 <name><value>DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.finish">
 <graphics><position x="18620.0" y="3140.0"/></graphics>
 <name><value>DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.exit">
 <graphics><position x="8392.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.again">
 <graphics><position x="8552.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKStop">
 <graphics><position x="8327.0" y="4570.0"/></graphics>
 <name><value>GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.start.StopGK">
 <graphics><position x="20440.0" y="4790.0"/></graphics>
 <name><value>GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.stop.StopGK">
 <graphics><position x="20440.0" y="5010.0"/></graphics>
 <name><value>GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.finish">
 <graphics><position x="20400.0" y="5340.0"/></graphics>
 <name><value>GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.finish">
 <graphics><position x="7442.0" y="5560.0"/></graphics>
 <name><value>GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4278.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4272.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4425.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4425.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="4425.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="4425.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="4425.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="4425.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="4425.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="4425.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="4425.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="4425.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="4425.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="4425.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="4425.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="4425.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="4425.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="4425.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="4425.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="4425.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="4425.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="4425.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="4561.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="4561.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="4425.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="4425.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="4425.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="4425.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="4425.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="4425.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="4425.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="4425.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="4425.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="4425.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="4685.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="4685.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="4685.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="4685.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="4685.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="4685.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="4685.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="4685.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="4703.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="4703.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2148.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2145.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4700.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4703.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4703.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4703.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="4685.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="4685.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="4685.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="4685.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="4685.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="4685.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="4685.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="4685.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="4425.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="4425.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="4425.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="4425.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="4425.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="4425.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="4425.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="4425.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="4425.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="4425.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="4561.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="4561.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="4425.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="4425.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="4425.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="4425.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="4425.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="4425.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="4425.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="4425.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="4425.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="4425.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="4425.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="4425.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="4425.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="4425.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="4425.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="4425.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="4425.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="4425.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="4425.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="4425.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="4272.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="4278.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4703.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="4706.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2307.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2301.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1689.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="3110.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="3110.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="3582.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="3582.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3125.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3122.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3579.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3582.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4048.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4051.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="3870.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="3870.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="4135.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="4135.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="4135.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="4135.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="4135.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="4135.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="4135.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="4135.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="4135.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="4135.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="4135.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="4135.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="4135.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="4135.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="4135.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="4135.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="4135.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="4135.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="4135.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="4135.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="3582.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="3582.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="3585.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="3582.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3582.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3582.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="3110.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="3110.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="1689.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3582.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3573.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2960.4" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2958.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3582.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3591.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3645.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3645.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="4225.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="4225.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="4225.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="4225.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="4225.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="4225.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="4225.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="4225.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="4225.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="4225.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="4225.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="4225.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="4225.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="4225.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="4225.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="4225.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="4225.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="4225.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="4225.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="4225.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="3950.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="3950.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="4193.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="4187.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2958.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2970.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4814.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4406.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4820.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1697.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4805.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4805.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4823.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2301.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2313.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5075.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5075.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="5075.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="5075.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5075.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5075.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="5075.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="5075.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="5075.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="5075.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="5075.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="5075.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="5075.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="5075.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="5075.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="5075.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="5075.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="5075.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="5075.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="5075.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="5101.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="5101.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="4875.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="4875.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="4875.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="4875.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="4875.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="4875.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="4875.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="4875.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="4875.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="4875.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="4875.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="4875.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="4875.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="4875.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="4875.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="4875.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="4875.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="4875.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="4875.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="4875.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="4875.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="4875.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="4832.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="4823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4814.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2970.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2958.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4820.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4406.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4823.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4805.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4805.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="1697.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4826.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4805.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4805.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="4805.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="4805.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="4805.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="4805.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="4805.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="4805.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="4805.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="4805.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="4805.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="4805.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="4805.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="4805.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="4805.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="4805.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="4805.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="4805.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="4805.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="4805.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="4805.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="4805.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="4840.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="4840.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="4840.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="4840.0" y="1262.0" curvePoint="false"/>
 <arcpath id="028" x="4840.0" y="1206.0" curvePoint="false"/>
 <arcpath id="029" x="4840.0" y="1152.0" curvePoint="false"/>
 <arcpath id="030" x="4840.0" y="1096.0" curvePoint="false"/>
 <arcpath id="031" x="4840.0" y="1042.0" curvePoint="false"/>
 <arcpath id="032" x="4840.0" y="986.0" curvePoint="false"/>
 <arcpath id="033" x="4840.0" y="932.0" curvePoint="false"/>
 <arcpath id="034" x="4840.0" y="876.0" curvePoint="false"/>
 <arcpath id="035" x="4840.0" y="822.0" curvePoint="false"/>
 <arcpath id="036" x="4840.0" y="766.0" curvePoint="false"/>
 <arcpath id="037" x="4840.0" y="712.0" curvePoint="false"/>
 <arcpath id="038" x="4840.0" y="656.0" curvePoint="false"/>
 <arcpath id="039" x="4840.0" y="602.0" curvePoint="false"/>
 <arcpath id="040" x="4840.0" y="546.0" curvePoint="false"/>
 <arcpath id="041" x="4840.0" y="492.0" curvePoint="false"/>
 <arcpath id="042" x="4840.0" y="436.0" curvePoint="false"/>
 <arcpath id="043" x="4840.0" y="382.0" curvePoint="false"/>
 <arcpath id="044" x="4890.0" y="326.0" curvePoint="false"/>
 <arcpath id="045" x="4890.0" y="272.0" curvePoint="false"/>
 <arcpath id="046" x="4890.0" y="224.0" curvePoint="false"/>
 <arcpath id="047" x="2155.2" y="224.0" curvePoint="false"/>
 <arcpath id="048" x="2155.2" y="216.0" curvePoint="false"/>
 <arcpath id="049" x="2148.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2148.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2150.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2150.4" y="220.0" curvePoint="false"/>
 <arcpath id="003" x="4880.0" y="220.0" curvePoint="false"/>
 <arcpath id="004" x="4880.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="4880.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="4725.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="4725.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="4725.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="4725.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="4725.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="4725.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="4725.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="4725.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="4725.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="4725.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="4725.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="4725.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="4725.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="4725.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="4725.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="4725.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="4725.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="4725.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="4725.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="4725.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="4610.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="4610.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="4610.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="4610.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="4610.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="4610.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="4610.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="4610.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="4610.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="4610.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="4610.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="4610.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="4610.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="4610.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="4610.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="4610.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="4610.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="4610.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="4610.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="4610.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="4610.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="4610.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="4083.2" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="4076.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4400.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4073.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4076.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1693.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="3825.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="3825.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4076.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4076.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2431.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2431.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4765.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="4765.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="4650.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="4650.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="4650.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="4650.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="4650.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="4650.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="4650.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="4650.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="4650.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="4650.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="4650.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="4650.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="4650.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="4650.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="4650.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="4650.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="4650.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="4650.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="4650.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="4650.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="4650.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="4650.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="4088.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="4076.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2958.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2965.2" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4064.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4076.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4076.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4083.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4610.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4610.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="4610.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="4610.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="4610.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="4610.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="4610.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="4610.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="4610.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="4610.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="4610.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="4610.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="4610.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="4610.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="4610.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="4610.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="4610.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="4610.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="4610.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="4610.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="4610.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="4610.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="4725.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="4725.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="4725.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="4725.0" y="1262.0" curvePoint="false"/>
 <arcpath id="028" x="4725.0" y="1206.0" curvePoint="false"/>
 <arcpath id="029" x="4725.0" y="1152.0" curvePoint="false"/>
 <arcpath id="030" x="4725.0" y="1096.0" curvePoint="false"/>
 <arcpath id="031" x="4725.0" y="1042.0" curvePoint="false"/>
 <arcpath id="032" x="4725.0" y="986.0" curvePoint="false"/>
 <arcpath id="033" x="4725.0" y="932.0" curvePoint="false"/>
 <arcpath id="034" x="4725.0" y="876.0" curvePoint="false"/>
 <arcpath id="035" x="4725.0" y="822.0" curvePoint="false"/>
 <arcpath id="036" x="4725.0" y="766.0" curvePoint="false"/>
 <arcpath id="037" x="4725.0" y="712.0" curvePoint="false"/>
 <arcpath id="038" x="4725.0" y="656.0" curvePoint="false"/>
 <arcpath id="039" x="4725.0" y="602.0" curvePoint="false"/>
 <arcpath id="040" x="4725.0" y="546.0" curvePoint="false"/>
 <arcpath id="041" x="4725.0" y="492.0" curvePoint="false"/>
 <arcpath id="042" x="4725.0" y="436.0" curvePoint="false"/>
 <arcpath id="043" x="4725.0" y="382.0" curvePoint="false"/>
 <arcpath id="044" x="4880.0" y="326.0" curvePoint="false"/>
 <arcpath id="045" x="4880.0" y="272.0" curvePoint="false"/>
 <arcpath id="046" x="4880.0" y="220.0" curvePoint="false"/>
 <arcpath id="047" x="2150.4" y="220.0" curvePoint="false"/>
 <arcpath id="048" x="2150.4" y="216.0" curvePoint="false"/>
 <arcpath id="049" x="2148.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4076.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4073.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4400.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4076.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4076.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="3825.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="3825.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="1693.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4076.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4078.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4538.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4538.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="4475.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="4475.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="4475.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="4475.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="4475.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="4475.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="4475.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="4475.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="4475.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="4475.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="4475.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="4475.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="4475.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="4475.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="4475.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="4475.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="4475.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="4475.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="4475.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="4475.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="4571.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="4571.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="2285.2" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="2278.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4076.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4068.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3128.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3125.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2148.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2160.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5035.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5035.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="5035.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="5035.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5035.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5035.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="5035.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="5035.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="5035.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="5035.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="5035.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="5035.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="5035.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="5035.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="5035.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="5035.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="5035.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="5035.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="5035.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="5035.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4985.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4973.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4397.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4765.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4765.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="4765.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="4765.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="4765.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="4765.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="4765.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="4765.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="4765.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="4765.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="4765.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="4765.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="4765.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="4765.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="4765.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="4765.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="4765.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="4765.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="4765.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="4765.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="4970.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="4973.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1703.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1703.0" y="2868.0" curvePoint="false"/>
 <arcpath id="003" x="4995.0" y="2868.0" curvePoint="false"/>
 <arcpath id="004" x="4995.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="4995.0" y="2802.0" curvePoint="false"/>
 <arcpath id="006" x="5142.0" y="2746.0" curvePoint="false"/>
 <arcpath id="007" x="5142.0" y="2692.0" curvePoint="false"/>
 <arcpath id="008" x="4995.0" y="2636.0" curvePoint="false"/>
 <arcpath id="009" x="4995.0" y="2582.0" curvePoint="false"/>
 <arcpath id="010" x="4995.0" y="2526.0" curvePoint="false"/>
 <arcpath id="011" x="4995.0" y="2472.0" curvePoint="false"/>
 <arcpath id="012" x="4995.0" y="2416.0" curvePoint="false"/>
 <arcpath id="013" x="4995.0" y="2362.0" curvePoint="false"/>
 <arcpath id="014" x="4995.0" y="2306.0" curvePoint="false"/>
 <arcpath id="015" x="4995.0" y="2252.0" curvePoint="false"/>
 <arcpath id="016" x="4995.0" y="2196.0" curvePoint="false"/>
 <arcpath id="017" x="4995.0" y="2142.0" curvePoint="false"/>
 <arcpath id="018" x="4995.0" y="2086.0" curvePoint="false"/>
 <arcpath id="019" x="4995.0" y="2032.0" curvePoint="false"/>
 <arcpath id="020" x="4995.0" y="1976.0" curvePoint="false"/>
 <arcpath id="021" x="4995.0" y="1922.0" curvePoint="false"/>
 <arcpath id="022" x="4995.0" y="1866.0" curvePoint="false"/>
 <arcpath id="023" x="4995.0" y="1812.0" curvePoint="false"/>
 <arcpath id="024" x="4995.0" y="1756.0" curvePoint="false"/>
 <arcpath id="025" x="4995.0" y="1702.0" curvePoint="false"/>
 <arcpath id="026" x="4995.0" y="1646.0" curvePoint="false"/>
 <arcpath id="027" x="4995.0" y="1592.0" curvePoint="false"/>
 <arcpath id="028" x="4995.0" y="1536.0" curvePoint="false"/>
 <arcpath id="029" x="4995.0" y="1482.0" curvePoint="false"/>
 <arcpath id="030" x="4976.0" y="1426.0" curvePoint="false"/>
 <arcpath id="031" x="4973.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5171.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="5171.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4995.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4995.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4995.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4995.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4995.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4995.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="4995.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="4995.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="4995.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="4995.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4995.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4995.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4995.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4995.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4995.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4995.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="4995.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="4995.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4995.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4995.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4979.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4973.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2278.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2290.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4961.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="4973.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4973.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4985.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="5035.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="5035.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="5035.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="5035.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="5035.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="5035.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="5035.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="5035.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="5035.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="5035.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="5035.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="5035.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="5035.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="5035.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="5035.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="5035.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="5035.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="5035.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="5035.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="5035.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="2160.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="2148.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4973.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4970.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4765.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4765.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="4765.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="4765.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="4765.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="4765.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="4765.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="4765.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="4765.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="4765.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="4765.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="4765.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="4765.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="4765.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="4765.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="4765.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="4765.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="4765.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="4765.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="4765.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="4397.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="4403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4973.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4976.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4995.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4995.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="4995.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="4995.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="4995.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="4995.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="4995.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="4995.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="4995.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="4995.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="4995.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="4995.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="4995.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="4995.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="4995.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="4995.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="4995.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="4995.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="4995.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="4995.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="4995.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="4995.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="5142.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="5142.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="4995.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="4995.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="4995.0" y="2868.0" curvePoint="false"/>
 <arcpath id="029" x="1703.0" y="2868.0" curvePoint="false"/>
 <arcpath id="030" x="1703.0" y="2912.0" curvePoint="false"/>
 <arcpath id="031" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4973.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4973.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="4955.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="4955.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="4955.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="4955.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="4955.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="4955.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="4955.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="4955.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="4955.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="4955.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="4955.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="4955.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="4955.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="4955.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="4955.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="4955.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="4955.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="4955.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="4955.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="4955.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="5053.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="5053.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4973.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4967.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="2437.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="2431.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2301.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2301.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="4510.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="4510.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="4510.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="4510.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="4510.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="4510.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="4510.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="4510.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="4510.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="4510.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="4345.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="4345.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="4345.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="4345.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="4345.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="4345.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="4345.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="4345.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="4345.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="4345.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4369.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4363.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1699.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1699.0" y="2860.0" curvePoint="false"/>
 <arcpath id="003" x="4915.0" y="2860.0" curvePoint="false"/>
 <arcpath id="004" x="4915.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="4915.0" y="2802.0" curvePoint="false"/>
 <arcpath id="006" x="4951.0" y="2746.0" curvePoint="false"/>
 <arcpath id="007" x="4951.0" y="2692.0" curvePoint="false"/>
 <arcpath id="008" x="4915.0" y="2636.0" curvePoint="false"/>
 <arcpath id="009" x="4915.0" y="2582.0" curvePoint="false"/>
 <arcpath id="010" x="4915.0" y="2526.0" curvePoint="false"/>
 <arcpath id="011" x="4915.0" y="2472.0" curvePoint="false"/>
 <arcpath id="012" x="4915.0" y="2416.0" curvePoint="false"/>
 <arcpath id="013" x="4915.0" y="2362.0" curvePoint="false"/>
 <arcpath id="014" x="4915.0" y="2306.0" curvePoint="false"/>
 <arcpath id="015" x="4915.0" y="2252.0" curvePoint="false"/>
 <arcpath id="016" x="4915.0" y="2196.0" curvePoint="false"/>
 <arcpath id="017" x="4915.0" y="2142.0" curvePoint="false"/>
 <arcpath id="018" x="4915.0" y="2086.0" curvePoint="false"/>
 <arcpath id="019" x="4915.0" y="2032.0" curvePoint="false"/>
 <arcpath id="020" x="4915.0" y="1976.0" curvePoint="false"/>
 <arcpath id="021" x="4915.0" y="1922.0" curvePoint="false"/>
 <arcpath id="022" x="4915.0" y="1866.0" curvePoint="false"/>
 <arcpath id="023" x="4915.0" y="1812.0" curvePoint="false"/>
 <arcpath id="024" x="4915.0" y="1756.0" curvePoint="false"/>
 <arcpath id="025" x="4915.0" y="1702.0" curvePoint="false"/>
 <arcpath id="026" x="4915.0" y="1646.0" curvePoint="false"/>
 <arcpath id="027" x="4915.0" y="1592.0" curvePoint="false"/>
 <arcpath id="028" x="4915.0" y="1536.0" curvePoint="false"/>
 <arcpath id="029" x="4915.0" y="1482.0" curvePoint="false"/>
 <arcpath id="030" x="4369.0" y="1426.0" curvePoint="false"/>
 <arcpath id="031" x="4363.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3125.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3122.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4385.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4385.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="4385.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="4385.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="4385.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="4385.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="4385.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="4385.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="4385.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="4385.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="4385.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="4385.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="4385.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="4385.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="4385.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="4385.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="4385.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="4385.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="4385.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="4385.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="4363.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="4363.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2278.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2280.4" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4357.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="4363.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4369.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="4345.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="4345.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="4345.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="4345.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="4345.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="4345.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="4345.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="4345.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="4345.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="4345.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="4510.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="4510.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="4510.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="4510.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="4510.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="4510.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="4510.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="4510.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="4510.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="4510.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="2301.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="2301.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4369.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4915.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4915.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="4915.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="4915.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="4915.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="4915.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="4915.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="4915.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="4915.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="4915.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="4915.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="4915.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="4915.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="4915.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="4915.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="4915.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="4915.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="4915.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="4915.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="4915.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="4915.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="4915.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="4951.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="4951.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="4915.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="4915.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="4915.0" y="2860.0" curvePoint="false"/>
 <arcpath id="029" x="1699.0" y="2860.0" curvePoint="false"/>
 <arcpath id="030" x="1699.0" y="2912.0" curvePoint="false"/>
 <arcpath id="031" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4357.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2295.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2295.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="2295.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="2295.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="2295.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="2295.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="2015.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="2015.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="2830.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="2830.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="2830.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="2830.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="2830.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="2830.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="2830.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="2830.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="2550.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="2550.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="2670.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="2670.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="2952.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="2958.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4363.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="2425.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="2431.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2301.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2295.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3990.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3990.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="3950.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="3950.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="3950.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="3950.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="3950.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="3950.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="3950.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="3950.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="3790.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="3790.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="3790.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="3790.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="3790.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="3790.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="3790.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="3790.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="3610.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="3610.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="3432.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="3438.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1687.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="3045.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="3554.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="3554.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="3572.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="3572.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="4065.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="4065.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="4065.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="4065.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="4065.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="4065.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="4065.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="4065.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="4065.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="4065.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="4065.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="4065.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="4065.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="4065.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="4065.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="4065.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="4065.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="4065.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="4065.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="4065.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="3438.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="3438.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4187.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4187.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="3444.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="3438.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2958.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2958.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2740.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="2740.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="2590.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="2590.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="2900.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="2900.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="2900.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="2900.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="2900.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="2900.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="2900.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="2900.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="2085.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="2085.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="2365.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="2365.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="2365.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="2365.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="2365.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="2365.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="3432.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="3438.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3438.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="3432.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="3610.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="3610.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="3790.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="3790.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="3790.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="3790.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="3790.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="3790.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="3790.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="3790.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="3950.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="3950.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="3950.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="3950.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="3950.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="3950.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="3950.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="3950.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="3990.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="3990.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="2295.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="2301.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3438.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="3438.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4065.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4065.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="4065.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="4065.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="4065.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="4065.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="4065.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="4065.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="4065.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="4065.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="4065.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="4065.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="4065.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="4065.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="4065.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="4065.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="4065.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="4065.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="4065.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="4065.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="3572.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="3572.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="3554.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="3554.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="3045.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="3045.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="1687.0" y="2912.0" curvePoint="false"/>
 <arcpath id="029" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3438.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="3438.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="4045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="4048.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3438.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="3444.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4295.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4295.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="4295.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="4295.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="4295.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="4295.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="4295.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="4295.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="4295.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="4295.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="4295.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="4295.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="4295.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="4295.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="4295.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="4295.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="4295.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="4295.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="4295.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="4295.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="3116.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="3125.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1691.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="3570.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="3570.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="3888.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="3888.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4278.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4278.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3885.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3888.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3888.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3888.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="3570.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="3570.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="1691.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3888.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3891.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4394.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1576.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1020.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="1020.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="1803.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="1803.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="705.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="705.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="705.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="705.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="705.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="705.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="705.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="705.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="505.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="505.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="505.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="505.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="505.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="505.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="505.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="505.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="505.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="505.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="505.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="505.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="355.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="355.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="355.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="355.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="355.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="355.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="355.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="355.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="260.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="260.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="260.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="260.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="264.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="264.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2148.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2140.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="261.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="264.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="264.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="264.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="260.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="260.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="260.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="260.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="355.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="355.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="355.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="355.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="355.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="355.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="355.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="355.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="505.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="505.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="505.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="505.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="505.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="505.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="505.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="505.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="505.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="505.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="505.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="505.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="705.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="705.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="705.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="705.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="705.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="705.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="705.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="705.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="1803.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="1803.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="1020.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="1020.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="1576.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="1588.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="264.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="267.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2289.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2301.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2194.714285714286" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2505.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2508.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2958.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2950.8" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2520.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2508.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2638.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2635.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2515.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2508.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1406.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2496.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2508.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2508.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2505.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2194.714285714286" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2508.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2520.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2950.8" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2958.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2508.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2510.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2482.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2485.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2508.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2500.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1510.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1507.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2198.1428571428573" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2833.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2836.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2958.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2955.6" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2848.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2836.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2638.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2641.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2843.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2836.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1642.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2824.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2836.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2836.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2833.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2198.1428571428573" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2836.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2848.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2955.6" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2958.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2836.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2838.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2488.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2485.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2836.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2828.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1781.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1778.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2184.4285714285716" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1134.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1137.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2958.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2946.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1149.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1137.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2638.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2629.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1144.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1137.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="320.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1125.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1137.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1137.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1134.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2184.4285714285716" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1137.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1149.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2946.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2958.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1137.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1139.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2476.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2485.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1137.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1129.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="445.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="448.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2181.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="835.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2278.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2266.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="260.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="260.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="260.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="260.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="260.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="260.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="260.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="260.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="260.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="260.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="260.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="260.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="260.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="260.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="260.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="260.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="260.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="260.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="260.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="260.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="260.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="260.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="260.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="260.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="811.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1778.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1769.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="830.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1400.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="815.8" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="823.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="835.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2181.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="811.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="260.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="260.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="260.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="260.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="260.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="260.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="260.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="260.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="260.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="260.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="260.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="260.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="260.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="260.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="260.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="260.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="260.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="260.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="260.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="260.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="260.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="260.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="260.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="260.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="2266.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="2278.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="825.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1630.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1639.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="823.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="820.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1504.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1507.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2201.5714285714284" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3196.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3199.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2278.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2275.6" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="2830.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="2830.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="2830.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="2830.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="2830.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="2830.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="2830.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="2830.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="2175.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="2175.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="3195.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="3195.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="3195.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="3195.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="3195.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="3195.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="3195.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="3195.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="3195.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="3195.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="3195.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="3195.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="3552.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="3552.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="3211.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="3199.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1778.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1787.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3191.8" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3199.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2485.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2494.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3201.4" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3199.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3199.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3196.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2201.5714285714284" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3199.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3211.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3552.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3552.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="3195.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="3195.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="3195.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="3195.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="3195.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="3195.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="3195.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="3195.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="3195.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="3195.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="3195.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="3195.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="2175.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="2175.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="2830.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="2830.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="2830.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="2830.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="2830.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="2830.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="2830.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="2830.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="2275.6" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="2278.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3199.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3187.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1648.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1639.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3199.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3206.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2647.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2638.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2187.8571428571427" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1498.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1486.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2278.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2270.8" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="355.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="355.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="355.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="355.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="355.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="355.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="355.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="355.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="355.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="355.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="355.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="355.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="355.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="355.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="355.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="355.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="355.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="355.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="355.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="355.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="355.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="355.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="583.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="583.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="1483.6" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="1486.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1778.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1775.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1493.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1486.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="326.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1474.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1486.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1486.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1498.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2187.8571428571427" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1486.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1483.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="583.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="583.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="355.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="355.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="355.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="355.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="355.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="355.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="355.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="355.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="355.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="355.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="355.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="355.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="355.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="355.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="355.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="355.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="355.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="355.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="355.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="355.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="355.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="355.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="2270.8" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="2278.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1486.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1488.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="1636.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="1639.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1486.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1478.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="451.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="448.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1507.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1498.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1420.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1420.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1420.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1420.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="1185.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="1185.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="1203.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="1203.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1732.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="1200.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="1203.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1203.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="1185.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="1185.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="1420.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="1420.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="1420.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="1420.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="1498.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="1507.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1203.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1206.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="1870.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1701.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1701.0" y="2864.0" curvePoint="false"/>
 <arcpath id="003" x="4955.0" y="2864.0" curvePoint="false"/>
 <arcpath id="004" x="4955.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="4955.0" y="2802.0" curvePoint="false"/>
 <arcpath id="006" x="4979.0" y="2746.0" curvePoint="false"/>
 <arcpath id="007" x="4979.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4412.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4985.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4979.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2205.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4973.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4979.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4979.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4979.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4955.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4955.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="4955.0" y="2864.0" curvePoint="false"/>
 <arcpath id="005" x="1701.0" y="2864.0" curvePoint="false"/>
 <arcpath id="006" x="1701.0" y="2912.0" curvePoint="false"/>
 <arcpath id="007" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4979.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4985.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4412.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4979.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4979.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2334.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2325.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2148.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2136.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="118.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1473.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="1467.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="1455.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="1455.0" y="5002.0" curvePoint="false"/>
 <arcpath id="004" x="1525.0" y="4946.0" curvePoint="false"/>
 <arcpath id="005" x="1525.0" y="4892.0" curvePoint="false"/>
 <arcpath id="006" x="1525.0" y="4836.0" curvePoint="false"/>
 <arcpath id="007" x="1525.0" y="4782.0" curvePoint="false"/>
 <arcpath id="008" x="1525.0" y="4726.0" curvePoint="false"/>
 <arcpath id="009" x="1525.0" y="4672.0" curvePoint="false"/>
 <arcpath id="010" x="1525.0" y="4616.0" curvePoint="false"/>
 <arcpath id="011" x="1525.0" y="4562.0" curvePoint="false"/>
 <arcpath id="012" x="1525.0" y="4506.0" curvePoint="false"/>
 <arcpath id="013" x="1525.0" y="4452.0" curvePoint="false"/>
 <arcpath id="014" x="1525.0" y="4396.0" curvePoint="false"/>
 <arcpath id="015" x="1525.0" y="4342.0" curvePoint="false"/>
 <arcpath id="016" x="65.0" y="4286.0" curvePoint="false"/>
 <arcpath id="017" x="65.0" y="4232.0" curvePoint="false"/>
 <arcpath id="018" x="65.0" y="4176.0" curvePoint="false"/>
 <arcpath id="019" x="65.0" y="4122.0" curvePoint="false"/>
 <arcpath id="020" x="65.0" y="4066.0" curvePoint="false"/>
 <arcpath id="021" x="65.0" y="4012.0" curvePoint="false"/>
 <arcpath id="022" x="65.0" y="3956.0" curvePoint="false"/>
 <arcpath id="023" x="65.0" y="3902.0" curvePoint="false"/>
 <arcpath id="024" x="65.0" y="3846.0" curvePoint="false"/>
 <arcpath id="025" x="65.0" y="3792.0" curvePoint="false"/>
 <arcpath id="026" x="65.0" y="3736.0" curvePoint="false"/>
 <arcpath id="027" x="65.0" y="3682.0" curvePoint="false"/>
 <arcpath id="028" x="65.0" y="3626.0" curvePoint="false"/>
 <arcpath id="029" x="65.0" y="3572.0" curvePoint="false"/>
 <arcpath id="030" x="65.0" y="3516.0" curvePoint="false"/>
 <arcpath id="031" x="65.0" y="3462.0" curvePoint="false"/>
 <arcpath id="032" x="65.0" y="3406.0" curvePoint="false"/>
 <arcpath id="033" x="65.0" y="3352.0" curvePoint="false"/>
 <arcpath id="034" x="65.0" y="3296.0" curvePoint="false"/>
 <arcpath id="035" x="65.0" y="3242.0" curvePoint="false"/>
 <arcpath id="036" x="65.0" y="3186.0" curvePoint="false"/>
 <arcpath id="037" x="65.0" y="3132.0" curvePoint="false"/>
 <arcpath id="038" x="65.0" y="3076.0" curvePoint="false"/>
 <arcpath id="039" x="65.0" y="3022.0" curvePoint="false"/>
 <arcpath id="040" x="65.0" y="2966.0" curvePoint="false"/>
 <arcpath id="041" x="65.0" y="2912.0" curvePoint="false"/>
 <arcpath id="042" x="65.0" y="2856.0" curvePoint="false"/>
 <arcpath id="043" x="65.0" y="2802.0" curvePoint="false"/>
 <arcpath id="044" x="65.0" y="2746.0" curvePoint="false"/>
 <arcpath id="045" x="65.0" y="2692.0" curvePoint="false"/>
 <arcpath id="046" x="65.0" y="2636.0" curvePoint="false"/>
 <arcpath id="047" x="65.0" y="2582.0" curvePoint="false"/>
 <arcpath id="048" x="65.0" y="2526.0" curvePoint="false"/>
 <arcpath id="049" x="65.0" y="2472.0" curvePoint="false"/>
 <arcpath id="050" x="65.0" y="2416.0" curvePoint="false"/>
 <arcpath id="051" x="65.0" y="2362.0" curvePoint="false"/>
 <arcpath id="052" x="65.0" y="2306.0" curvePoint="false"/>
 <arcpath id="053" x="65.0" y="2252.0" curvePoint="false"/>
 <arcpath id="054" x="65.0" y="2196.0" curvePoint="false"/>
 <arcpath id="055" x="65.0" y="2142.0" curvePoint="false"/>
 <arcpath id="056" x="65.0" y="2086.0" curvePoint="false"/>
 <arcpath id="057" x="65.0" y="2032.0" curvePoint="false"/>
 <arcpath id="058" x="65.0" y="1976.0" curvePoint="false"/>
 <arcpath id="059" x="65.0" y="1922.0" curvePoint="false"/>
 <arcpath id="060" x="65.0" y="1866.0" curvePoint="false"/>
 <arcpath id="061" x="65.0" y="1812.0" curvePoint="false"/>
 <arcpath id="062" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="063" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="064" x="65.0" y="1646.0" curvePoint="false"/>
 <arcpath id="065" x="65.0" y="1592.0" curvePoint="false"/>
 <arcpath id="066" x="65.0" y="1536.0" curvePoint="false"/>
 <arcpath id="067" x="65.0" y="1482.0" curvePoint="false"/>
 <arcpath id="068" x="65.0" y="1426.0" curvePoint="false"/>
 <arcpath id="069" x="65.0" y="1372.0" curvePoint="false"/>
 <arcpath id="070" x="65.0" y="1316.0" curvePoint="false"/>
 <arcpath id="071" x="65.0" y="1262.0" curvePoint="false"/>
 <arcpath id="072" x="65.0" y="1206.0" curvePoint="false"/>
 <arcpath id="073" x="65.0" y="1152.0" curvePoint="false"/>
 <arcpath id="074" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="075" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="076" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="077" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="078" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="079" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="080" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="081" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="082" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="083" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="084" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="085" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="086" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="087" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="088" x="115.0" y="326.0" curvePoint="false"/>
 <arcpath id="089" x="118.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="118.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="118.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2136.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2148.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="118.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="121.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="135.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="135.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="135.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="135.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="135.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="135.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="135.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="135.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="135.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="135.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="135.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="135.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="135.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="135.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="135.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="135.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="135.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="135.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="135.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="135.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="135.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="135.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="135.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="135.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="135.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="135.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="135.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="135.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="135.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="135.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="135.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="135.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="135.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="135.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="135.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="135.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="135.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="135.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="135.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="135.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="135.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="135.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="135.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="135.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="135.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="135.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="135.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="135.0" y="2966.0" curvePoint="false"/>
 <arcpath id="050" x="135.0" y="3022.0" curvePoint="false"/>
 <arcpath id="051" x="135.0" y="3076.0" curvePoint="false"/>
 <arcpath id="052" x="135.0" y="3132.0" curvePoint="false"/>
 <arcpath id="053" x="135.0" y="3186.0" curvePoint="false"/>
 <arcpath id="054" x="135.0" y="3242.0" curvePoint="false"/>
 <arcpath id="055" x="135.0" y="3296.0" curvePoint="false"/>
 <arcpath id="056" x="135.0" y="3352.0" curvePoint="false"/>
 <arcpath id="057" x="135.0" y="3406.0" curvePoint="false"/>
 <arcpath id="058" x="135.0" y="3462.0" curvePoint="false"/>
 <arcpath id="059" x="135.0" y="3516.0" curvePoint="false"/>
 <arcpath id="060" x="135.0" y="3572.0" curvePoint="false"/>
 <arcpath id="061" x="135.0" y="3626.0" curvePoint="false"/>
 <arcpath id="062" x="135.0" y="3682.0" curvePoint="false"/>
 <arcpath id="063" x="135.0" y="3736.0" curvePoint="false"/>
 <arcpath id="064" x="135.0" y="3792.0" curvePoint="false"/>
 <arcpath id="065" x="135.0" y="3846.0" curvePoint="false"/>
 <arcpath id="066" x="135.0" y="3902.0" curvePoint="false"/>
 <arcpath id="067" x="135.0" y="3956.0" curvePoint="false"/>
 <arcpath id="068" x="135.0" y="4012.0" curvePoint="false"/>
 <arcpath id="069" x="135.0" y="4066.0" curvePoint="false"/>
 <arcpath id="070" x="135.0" y="4122.0" curvePoint="false"/>
 <arcpath id="071" x="135.0" y="4176.0" curvePoint="false"/>
 <arcpath id="072" x="135.0" y="4232.0" curvePoint="false"/>
 <arcpath id="073" x="135.0" y="4286.0" curvePoint="false"/>
 <arcpath id="074" x="1570.0" y="4342.0" curvePoint="false"/>
 <arcpath id="075" x="1570.0" y="4396.0" curvePoint="false"/>
 <arcpath id="076" x="1570.0" y="4452.0" curvePoint="false"/>
 <arcpath id="077" x="1570.0" y="4506.0" curvePoint="false"/>
 <arcpath id="078" x="1570.0" y="4562.0" curvePoint="false"/>
 <arcpath id="079" x="1570.0" y="4616.0" curvePoint="false"/>
 <arcpath id="080" x="1570.0" y="4672.0" curvePoint="false"/>
 <arcpath id="081" x="1570.0" y="4726.0" curvePoint="false"/>
 <arcpath id="082" x="1570.0" y="4782.0" curvePoint="false"/>
 <arcpath id="083" x="1570.0" y="4836.0" curvePoint="false"/>
 <arcpath id="084" x="1570.0" y="4892.0" curvePoint="false"/>
 <arcpath id="085" x="1570.0" y="4946.0" curvePoint="false"/>
 <arcpath id="086" x="1570.0" y="5002.0" curvePoint="false"/>
 <arcpath id="087" x="1570.0" y="5056.0" curvePoint="false"/>
 <arcpath id="088" x="1581.0" y="5112.0" curvePoint="false"/>
 <arcpath id="089" x="1584.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1908.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1908.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1953.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1953.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1887.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="1884.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="1620.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="1620.0" y="4232.0" curvePoint="false"/>
 <arcpath id="004" x="220.0" y="4176.0" curvePoint="false"/>
 <arcpath id="005" x="220.0" y="4122.0" curvePoint="false"/>
 <arcpath id="006" x="220.0" y="4066.0" curvePoint="false"/>
 <arcpath id="007" x="220.0" y="4012.0" curvePoint="false"/>
 <arcpath id="008" x="220.0" y="3956.0" curvePoint="false"/>
 <arcpath id="009" x="220.0" y="3902.0" curvePoint="false"/>
 <arcpath id="010" x="220.0" y="3846.0" curvePoint="false"/>
 <arcpath id="011" x="220.0" y="3792.0" curvePoint="false"/>
 <arcpath id="012" x="220.0" y="3736.0" curvePoint="false"/>
 <arcpath id="013" x="220.0" y="3682.0" curvePoint="false"/>
 <arcpath id="014" x="220.0" y="3626.0" curvePoint="false"/>
 <arcpath id="015" x="220.0" y="3572.0" curvePoint="false"/>
 <arcpath id="016" x="220.0" y="3516.0" curvePoint="false"/>
 <arcpath id="017" x="220.0" y="3462.0" curvePoint="false"/>
 <arcpath id="018" x="220.0" y="3406.0" curvePoint="false"/>
 <arcpath id="019" x="220.0" y="3352.0" curvePoint="false"/>
 <arcpath id="020" x="220.0" y="3296.0" curvePoint="false"/>
 <arcpath id="021" x="220.0" y="3242.0" curvePoint="false"/>
 <arcpath id="022" x="220.0" y="3186.0" curvePoint="false"/>
 <arcpath id="023" x="220.0" y="3132.0" curvePoint="false"/>
 <arcpath id="024" x="220.0" y="3076.0" curvePoint="false"/>
 <arcpath id="025" x="220.0" y="3022.0" curvePoint="false"/>
 <arcpath id="026" x="220.0" y="2966.0" curvePoint="false"/>
 <arcpath id="027" x="220.0" y="2912.0" curvePoint="false"/>
 <arcpath id="028" x="220.0" y="2856.0" curvePoint="false"/>
 <arcpath id="029" x="220.0" y="2802.0" curvePoint="false"/>
 <arcpath id="030" x="220.0" y="2746.0" curvePoint="false"/>
 <arcpath id="031" x="220.0" y="2692.0" curvePoint="false"/>
 <arcpath id="032" x="220.0" y="2636.0" curvePoint="false"/>
 <arcpath id="033" x="220.0" y="2582.0" curvePoint="false"/>
 <arcpath id="034" x="220.0" y="2526.0" curvePoint="false"/>
 <arcpath id="035" x="220.0" y="2472.0" curvePoint="false"/>
 <arcpath id="036" x="220.0" y="2416.0" curvePoint="false"/>
 <arcpath id="037" x="220.0" y="2362.0" curvePoint="false"/>
 <arcpath id="038" x="220.0" y="2306.0" curvePoint="false"/>
 <arcpath id="039" x="220.0" y="2252.0" curvePoint="false"/>
 <arcpath id="040" x="220.0" y="2196.0" curvePoint="false"/>
 <arcpath id="041" x="220.0" y="2142.0" curvePoint="false"/>
 <arcpath id="042" x="220.0" y="2086.0" curvePoint="false"/>
 <arcpath id="043" x="220.0" y="2032.0" curvePoint="false"/>
 <arcpath id="044" x="220.0" y="1976.0" curvePoint="false"/>
 <arcpath id="045" x="220.0" y="1922.0" curvePoint="false"/>
 <arcpath id="046" x="220.0" y="1866.0" curvePoint="false"/>
 <arcpath id="047" x="220.0" y="1812.0" curvePoint="false"/>
 <arcpath id="048" x="220.0" y="1756.0" curvePoint="false"/>
 <arcpath id="049" x="220.0" y="1702.0" curvePoint="false"/>
 <arcpath id="050" x="220.0" y="1646.0" curvePoint="false"/>
 <arcpath id="051" x="220.0" y="1592.0" curvePoint="false"/>
 <arcpath id="052" x="220.0" y="1536.0" curvePoint="false"/>
 <arcpath id="053" x="220.0" y="1482.0" curvePoint="false"/>
 <arcpath id="054" x="220.0" y="1426.0" curvePoint="false"/>
 <arcpath id="055" x="220.0" y="1372.0" curvePoint="false"/>
 <arcpath id="056" x="220.0" y="1316.0" curvePoint="false"/>
 <arcpath id="057" x="220.0" y="1262.0" curvePoint="false"/>
 <arcpath id="058" x="220.0" y="1206.0" curvePoint="false"/>
 <arcpath id="059" x="220.0" y="1152.0" curvePoint="false"/>
 <arcpath id="060" x="220.0" y="1096.0" curvePoint="false"/>
 <arcpath id="061" x="220.0" y="1042.0" curvePoint="false"/>
 <arcpath id="062" x="220.0" y="986.0" curvePoint="false"/>
 <arcpath id="063" x="220.0" y="932.0" curvePoint="false"/>
 <arcpath id="064" x="220.0" y="876.0" curvePoint="false"/>
 <arcpath id="065" x="220.0" y="822.0" curvePoint="false"/>
 <arcpath id="066" x="220.0" y="766.0" curvePoint="false"/>
 <arcpath id="067" x="220.0" y="712.0" curvePoint="false"/>
 <arcpath id="068" x="220.0" y="656.0" curvePoint="false"/>
 <arcpath id="069" x="220.0" y="602.0" curvePoint="false"/>
 <arcpath id="070" x="220.0" y="546.0" curvePoint="false"/>
 <arcpath id="071" x="220.0" y="492.0" curvePoint="false"/>
 <arcpath id="072" x="220.0" y="436.0" curvePoint="false"/>
 <arcpath id="073" x="220.0" y="382.0" curvePoint="false"/>
 <arcpath id="074" x="1950.0" y="326.0" curvePoint="false"/>
 <arcpath id="075" x="1953.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1953.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1953.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1908.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1908.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1953.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1956.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3905.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="3905.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="3905.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="3905.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="3905.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="3905.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="3905.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="3905.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="3745.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="3745.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="3745.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="3745.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="3745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="3745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="3680.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="3680.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="3500.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="3500.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="3320.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="3320.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="3570.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="3570.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="3570.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="3570.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="3570.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="3570.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="3280.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="3280.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="3280.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="3280.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="3280.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="3280.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="3280.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="3280.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="3280.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="3280.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="3280.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="3280.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="3280.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="3280.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="3562.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="3562.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="3544.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="3544.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="2865.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="2865.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="2435.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="2435.0" y="2966.0" curvePoint="false"/>
 <arcpath id="050" x="2435.0" y="3022.0" curvePoint="false"/>
 <arcpath id="051" x="2435.0" y="3076.0" curvePoint="false"/>
 <arcpath id="052" x="2210.0" y="3132.0" curvePoint="false"/>
 <arcpath id="053" x="2210.0" y="3186.0" curvePoint="false"/>
 <arcpath id="054" x="2210.0" y="3242.0" curvePoint="false"/>
 <arcpath id="055" x="2210.0" y="3296.0" curvePoint="false"/>
 <arcpath id="056" x="2210.0" y="3352.0" curvePoint="false"/>
 <arcpath id="057" x="2210.0" y="3406.0" curvePoint="false"/>
 <arcpath id="058" x="2210.0" y="3462.0" curvePoint="false"/>
 <arcpath id="059" x="2210.0" y="3516.0" curvePoint="false"/>
 <arcpath id="060" x="1970.0" y="3572.0" curvePoint="false"/>
 <arcpath id="061" x="1970.0" y="3626.0" curvePoint="false"/>
 <arcpath id="062" x="1970.0" y="3682.0" curvePoint="false"/>
 <arcpath id="063" x="1970.0" y="3736.0" curvePoint="false"/>
 <arcpath id="064" x="1970.0" y="3792.0" curvePoint="false"/>
 <arcpath id="065" x="1970.0" y="3846.0" curvePoint="false"/>
 <arcpath id="066" x="1970.0" y="3902.0" curvePoint="false"/>
 <arcpath id="067" x="1970.0" y="3956.0" curvePoint="false"/>
 <arcpath id="068" x="1970.0" y="4012.0" curvePoint="false"/>
 <arcpath id="069" x="1970.0" y="4066.0" curvePoint="false"/>
 <arcpath id="070" x="1970.0" y="4122.0" curvePoint="false"/>
 <arcpath id="071" x="1970.0" y="4176.0" curvePoint="false"/>
 <arcpath id="072" x="1970.0" y="4232.0" curvePoint="false"/>
 <arcpath id="073" x="1970.0" y="4286.0" curvePoint="false"/>
 <arcpath id="074" x="1780.0" y="4342.0" curvePoint="false"/>
 <arcpath id="075" x="1783.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1695.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4565.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4565.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4583.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4583.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3329.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4580.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4583.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4583.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4583.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4565.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4565.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="1695.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4583.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4586.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3434.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3431.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3431.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3428.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3738.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3735.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3735.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3732.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3323.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17477.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="17471.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6475.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6475.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3318.285714285714" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6481.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6475.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2325.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2319.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6475.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6475.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6475.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6475.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="17471.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="17477.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6475.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6481.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3318.285714285714" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6475.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6469.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="6469.0" y="2534.0" curvePoint="false"/>
 <arcpath id="003" x="2187.0" y="2534.0" curvePoint="false"/>
 <arcpath id="004" x="2187.0" y="2582.0" curvePoint="false"/>
 <arcpath id="005" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17477.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="17477.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="7126.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="7126.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3328.5714285714284" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7120.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7126.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4409.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7132.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7126.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7126.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7126.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="17477.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="17477.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7126.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7120.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3328.5714285714284" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7126.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7126.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4284.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4278.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16952.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16946.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="5986.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="5983.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3317.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2050.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2050.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="5980.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="5983.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1585.6" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="5980.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="5983.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5983.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="5986.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="16946.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="16952.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5983.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="5980.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="2050.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="2050.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="3317.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5983.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="5986.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1707.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16057.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16045.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="5808.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="5802.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3311.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1890.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1890.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1890.0" y="2754.0" curvePoint="false"/>
 <arcpath id="005" x="5802.0" y="2754.0" curvePoint="false"/>
 <arcpath id="006" x="5802.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5802.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2191.285714285714" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1823.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1823.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1823.0" y="2750.0" curvePoint="false"/>
 <arcpath id="005" x="5796.0" y="2750.0" curvePoint="false"/>
 <arcpath id="006" x="5796.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5802.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1705.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="5805.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="5802.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5802.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="5808.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="16045.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="16057.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5802.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="5802.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="5802.0" y="2754.0" curvePoint="false"/>
 <arcpath id="003" x="1890.0" y="2754.0" curvePoint="false"/>
 <arcpath id="004" x="1890.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="1890.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="3311.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5802.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="5796.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="5796.0" y="2750.0" curvePoint="false"/>
 <arcpath id="003" x="1823.0" y="2750.0" curvePoint="false"/>
 <arcpath id="004" x="1823.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="1823.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="2191.285714285714" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5802.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="5799.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1580.8" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1588.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14324.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="5742.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="5739.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3311.4285714285716" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="5751.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="5739.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1738.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="1490.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="1490.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="1620.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="1620.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="5736.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="5739.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1507.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1510.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="5733.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="5739.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1639.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1639.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="5739.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="5739.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5739.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5742.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="14324.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="14332.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5739.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5751.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3311.4285714285716" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5739.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5736.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="1620.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="1620.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="1490.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="1490.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="1345.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="1345.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="1738.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5739.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5727.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1403.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5739.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5745.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1778.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1778.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14328.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6098.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6095.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3314.8571428571427" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6107.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6095.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1744.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="1970.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="1970.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="1855.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="1855.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="1680.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="1680.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="6092.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="6095.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1507.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1516.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6089.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6095.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2485.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2485.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6095.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6095.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6095.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6098.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="14328.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="14332.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6095.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6107.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3314.8571428571427" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6095.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6092.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="1680.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="1680.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="1855.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="1855.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="1970.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="1970.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="1744.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6095.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6083.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1409.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6095.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6101.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2638.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2638.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14320.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="5400.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="5397.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3308.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="5409.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="5397.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1726.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="1100.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="1100.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="1100.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="1100.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="1100.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="1100.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="5394.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="5397.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1507.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1504.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="5403.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="5397.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="323.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="5385.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="5397.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5397.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5400.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="14320.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="14332.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5397.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5409.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3308.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5397.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5394.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="1100.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="1100.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="1100.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="1100.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="1100.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="1100.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="1726.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5397.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5397.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1397.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5397.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5391.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="448.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="448.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14332.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6885.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6882.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3325.1428571428573" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6876.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6882.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1750.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="4175.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="4175.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="4175.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="4175.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="4175.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="4175.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="6879.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="6882.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4403.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4403.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6888.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6882.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6882.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6885.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="14332.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="14332.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6882.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6876.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3325.1428571428573" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6882.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6879.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="4175.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="4175.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="4175.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="4175.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="4175.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="4175.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="1750.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6882.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6882.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4278.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4278.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12978.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12969.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="5452.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="5452.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1870.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="5455.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="5452.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5452.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="5452.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="12969.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="12978.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5452.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="5449.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1729.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13752.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="13749.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="6032.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="6032.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3321.714285714286" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6725.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6725.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6534.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6534.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6534.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6534.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6534.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6534.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6534.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6534.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6534.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6534.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="6054.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="6054.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="6038.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="6032.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2325.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2325.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6715.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6715.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6229.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6229.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6149.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6149.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6149.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6149.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6149.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6149.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6264.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6264.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="5879.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="5879.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="6032.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="6032.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6032.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="6032.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="13749.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="13752.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6032.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="6038.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6054.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="6054.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="6534.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="6534.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="6534.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="6534.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="6534.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="6534.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="6534.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="6534.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="6534.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="6534.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="6725.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="6725.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="3321.714285714286" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6032.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="6026.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="5554.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="5554.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="5879.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="5879.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="6014.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="6014.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="6014.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="6014.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="5844.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="5844.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="5729.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="5729.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="6447.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="6447.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="6447.0" y="2530.0" curvePoint="false"/>
 <arcpath id="017" x="2181.0" y="2530.0" curvePoint="false"/>
 <arcpath id="018" x="2181.0" y="2582.0" curvePoint="false"/>
 <arcpath id="019" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to StopGK.GKStopped" source="action.StopGK" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20500.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="20497.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="5612.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="5612.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKStopped to StopGK.GKStopped" source="NOT_GKStopped" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1584.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="1587.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="5615.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="5612.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to action.StopGK" source="StopGK.GKStopped" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5612.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="5612.0" y="5002.0" curvePoint="false"/>
 <arcpath id="002" x="20497.0" y="4946.0" curvePoint="false"/>
 <arcpath id="003" x="20500.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to GKStopped" source="StopGK.GKStopped" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5612.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="5609.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="1473.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="1473.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.NOT_GKHasBall" source="GKTask.begin" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8637.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="8637.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="8664.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="8664.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="8752.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="8752.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKTask.when.NOT_GKHasBall" source="NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1709.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="8999.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="8999.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="8999.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="8999.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="9209.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="9209.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="9449.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="9449.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="9449.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="9449.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="9449.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="9449.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="9449.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="9449.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="9449.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="9449.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="9449.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="9449.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="9449.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="9449.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="9449.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="9449.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="9449.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="9449.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="9449.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="9449.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="9344.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="9344.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="9414.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="9414.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="9549.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="9549.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="9549.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="9549.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="9549.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="9549.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="9549.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="9549.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="9619.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="9619.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="9619.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="9619.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="9619.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="9619.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="9619.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="9619.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="8755.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="8752.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to GKTask.when.NOT_GKHasBall.held" source="GKTask.when.NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8752.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="8749.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="8637.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="8637.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to NOT_GKHasBall" source="GKTask.when.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8752.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="8755.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="9619.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="9619.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="9619.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="9619.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="9619.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="9619.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="9619.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="9619.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="9549.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="9549.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="9549.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="9549.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="9549.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="9549.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="9549.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="9549.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="9414.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="9414.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="9344.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="9344.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="9449.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="9449.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="9449.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="9449.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="9449.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="9449.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="9449.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="9449.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="9449.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="9449.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="9449.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="9449.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="9449.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="9449.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="9449.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="9449.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="9449.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="9449.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="9449.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="9449.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="9209.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="9209.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="8999.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="8999.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="8999.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="8999.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="1709.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall.held to GKTask.call.GKDefend" source="GKTask.when.NOT_GKHasBall.held" target="GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8637.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="8637.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="8637.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="8637.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to task.GKDefend" source="GKTask.call.GKDefend" target="task.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8637.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8634.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="9737.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="9737.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to GKDefend.begin" source="GKTask.call.GKDefend" target="GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8637.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8640.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11142.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11142.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.GKSeeBall" source="GKDefend.begin" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11142.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11139.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="10977.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="10977.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKDefend.when.GKSeeBall" source="GKSeeBall" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3320.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3332.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="11539.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="11539.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="11539.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="11539.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="11539.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="11539.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="11539.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="11539.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="11539.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="11539.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="11539.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="11539.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="11199.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="11199.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="11329.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="11329.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="11329.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="11329.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="11329.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="11329.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="11159.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="11159.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="11079.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="11079.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="11079.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="11079.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="11039.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="11039.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="11257.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="11257.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="11243.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="11243.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="10980.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="10977.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKDefend.when.GKSeeBall.held" source="GKDefend.when.GKSeeBall" target="GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10977.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10974.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11017.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11017.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKSeeBall" source="GKDefend.when.GKSeeBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10977.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="10980.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="11243.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="11243.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="11257.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="11257.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="11039.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="11039.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="11079.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="11079.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="11079.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="11079.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="11159.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="11159.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="11329.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="11329.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="11329.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="11329.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="11329.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="11329.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="11199.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="11199.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="11539.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="11539.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="11539.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="11539.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="11539.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="11539.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="11539.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="11539.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="11539.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="11539.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="11539.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="11539.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="3332.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="3320.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall.held to GKDefend.call.BallInterception" source="GKDefend.when.GKSeeBall.held" target="GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11017.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="11017.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="11017.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="11017.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to task.BallInterception" source="GKDefend.call.BallInterception" target="task.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11017.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11014.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="12117.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="12117.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to BallInterception.begin" source="GKDefend.call.BallInterception" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11017.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="11020.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="14332.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="14332.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="14329.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="14344.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="14344.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2958.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2964.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2964.0" y="2538.0" curvePoint="false"/>
 <arcpath id="003" x="14724.0" y="2538.0" curvePoint="false"/>
 <arcpath id="004" x="14724.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="14724.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="14634.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="14634.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="14669.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="14669.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="14669.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="14669.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="14669.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="14669.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="14834.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="14834.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="14159.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="14159.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="14439.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="14439.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="14612.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="14612.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="14782.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="14782.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="14259.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="14259.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="13804.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="13804.0" y="1262.0" curvePoint="false"/>
 <arcpath id="028" x="14341.0" y="1206.0" curvePoint="false"/>
 <arcpath id="029" x="14344.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14344.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14347.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="13949.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="13949.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="14287.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="14287.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14344.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14341.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="13804.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="13804.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="14259.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="14259.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="14782.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="14782.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="14612.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="14612.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="14439.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="14439.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="14159.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="14159.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="14834.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="14834.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="14669.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="14669.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="14669.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="14669.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="14669.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="14669.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="14634.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="14634.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="14724.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="14724.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="14724.0" y="2538.0" curvePoint="false"/>
 <arcpath id="027" x="2964.0" y="2538.0" curvePoint="false"/>
 <arcpath id="028" x="2964.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="2958.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14287.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="14287.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="14535.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="14535.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14535.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14535.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14323.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="14323.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14323.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14323.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="13897.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="13897.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13897.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="13894.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="15682.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="15682.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13897.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="13900.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="17372.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="17372.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17372.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="17372.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="17442.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="17442.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2325.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2331.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="17389.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="17389.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="17269.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="17269.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="17398.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="17398.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="17419.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="17419.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="17304.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="17304.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="17445.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="17442.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17442.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="17439.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="17119.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="17119.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="17137.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="17137.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17442.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="17445.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="17304.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="17304.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="17419.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="17419.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="17398.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="17398.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="17269.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="17269.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="17389.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="17389.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="2331.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="2325.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17137.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="17137.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="17137.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="17137.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17137.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="17140.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="17477.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="17477.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17137.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="17134.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="16652.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="16652.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17477.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="17483.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="16920.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="16917.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16652.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="16652.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="16914.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="16917.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2205.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="16914.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="16917.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16917.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16920.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="17234.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="17234.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="17349.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="17349.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="17418.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="17418.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="16854.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="16854.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="16806.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="16797.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16917.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16914.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2205.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17372.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="17366.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="16117.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="16117.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2199.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="16447.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="16447.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="16482.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="16482.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="16584.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="16584.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="16314.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="16314.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="16184.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="16184.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="16114.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="16117.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16117.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="16120.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="16224.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="16224.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="16452.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="16452.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16117.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="16114.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="16184.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="16184.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="16314.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="16314.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="16584.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="16584.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="16482.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="16482.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="16447.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="16447.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="2199.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16452.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="16455.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="16832.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="16832.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16832.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="16832.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="16945.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="16945.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16945.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="16945.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="17189.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="17189.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17189.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="17186.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="17044.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="17044.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="16949.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="16952.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17189.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="17192.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="17154.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="17154.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="17137.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="17137.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16952.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16952.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="17227.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="17227.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17137.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="17137.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="17233.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="17227.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2325.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2328.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2400.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2400.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="2400.0" y="2762.0" curvePoint="false"/>
 <arcpath id="005" x="17221.0" y="2762.0" curvePoint="false"/>
 <arcpath id="006" x="17221.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="17227.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17227.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="17227.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="16814.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="16814.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="16800.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="16797.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17227.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="17221.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="17221.0" y="2762.0" curvePoint="false"/>
 <arcpath id="003" x="2400.0" y="2762.0" curvePoint="false"/>
 <arcpath id="004" x="2400.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="2400.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="2328.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="2325.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16452.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="16449.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="16117.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="16117.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16117.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="16117.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="16242.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="16242.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16242.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="16242.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="16242.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="16242.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16242.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16239.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="16134.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="16134.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="16060.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="16057.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16242.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="16899.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="16899.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="16557.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="16557.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16057.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16063.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="16279.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16282.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16557.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16554.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="16285.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16282.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1600.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="16279.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="16282.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16282.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16285.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="16669.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="16669.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="16788.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="16797.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16282.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16279.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1600.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1588.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16057.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16069.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="16997.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16997.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16557.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16560.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="17003.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="16997.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2325.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2322.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2330.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2330.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="2330.0" y="2758.0" curvePoint="false"/>
 <arcpath id="005" x="16991.0" y="2758.0" curvePoint="false"/>
 <arcpath id="006" x="16991.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="16997.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16997.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16997.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="16709.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="16709.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="16794.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="16797.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16997.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="16991.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="16991.0" y="2758.0" curvePoint="false"/>
 <arcpath id="003" x="2330.0" y="2758.0" curvePoint="false"/>
 <arcpath id="004" x="2330.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="2330.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="2322.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="2325.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16797.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="16794.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="16490.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="16487.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1591.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1620.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1620.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="16484.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="16487.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16487.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="16487.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="16487.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="16487.0" y="3265.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16487.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="16484.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="1620.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="1620.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="1591.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="1588.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16797.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="16800.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="17532.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="17532.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1702.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="2975.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="2975.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="17526.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="17532.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17532.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="17538.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="17689.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="17689.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="17689.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="17689.0" y="2912.0" curvePoint="false"/>
 <arcpath id="006" x="17689.0" y="2856.0" curvePoint="false"/>
 <arcpath id="007" x="17689.0" y="2802.0" curvePoint="false"/>
 <arcpath id="008" x="17689.0" y="2746.0" curvePoint="false"/>
 <arcpath id="009" x="17689.0" y="2692.0" curvePoint="false"/>
 <arcpath id="010" x="17689.0" y="2636.0" curvePoint="false"/>
 <arcpath id="011" x="17689.0" y="2582.0" curvePoint="false"/>
 <arcpath id="012" x="17689.0" y="2526.0" curvePoint="false"/>
 <arcpath id="013" x="17689.0" y="2472.0" curvePoint="false"/>
 <arcpath id="014" x="17689.0" y="2416.0" curvePoint="false"/>
 <arcpath id="015" x="17689.0" y="2362.0" curvePoint="false"/>
 <arcpath id="016" x="17689.0" y="2306.0" curvePoint="false"/>
 <arcpath id="017" x="17689.0" y="2252.0" curvePoint="false"/>
 <arcpath id="018" x="17689.0" y="2196.0" curvePoint="false"/>
 <arcpath id="019" x="17689.0" y="2142.0" curvePoint="false"/>
 <arcpath id="020" x="17689.0" y="2086.0" curvePoint="false"/>
 <arcpath id="021" x="17689.0" y="2032.0" curvePoint="false"/>
 <arcpath id="022" x="17689.0" y="1976.0" curvePoint="false"/>
 <arcpath id="023" x="17689.0" y="1922.0" curvePoint="false"/>
 <arcpath id="024" x="17378.0" y="1866.0" curvePoint="false"/>
 <arcpath id="025" x="17372.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17532.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="17526.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="2975.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="2975.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="1702.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16487.0" y="3265.0" curvePoint="false"/>
 <arcpath id="001" x="16487.0" y="3296.0" curvePoint="false"/>
 <arcpath id="002" x="16519.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="16522.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15682.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="15682.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15664.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15664.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="15739.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="15739.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="15739.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="15739.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="15739.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="15739.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="15739.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="15739.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="15739.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="15739.0" y="2526.0" curvePoint="false"/>
 <arcpath id="014" x="15739.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="15739.0" y="2636.0" curvePoint="false"/>
 <arcpath id="016" x="15934.0" y="2692.0" curvePoint="false"/>
 <arcpath id="017" x="15934.0" y="2746.0" curvePoint="false"/>
 <arcpath id="018" x="15934.0" y="2802.0" curvePoint="false"/>
 <arcpath id="019" x="15934.0" y="2856.0" curvePoint="false"/>
 <arcpath id="020" x="16384.0" y="2912.0" curvePoint="false"/>
 <arcpath id="021" x="16384.0" y="2966.0" curvePoint="false"/>
 <arcpath id="022" x="16384.0" y="3022.0" curvePoint="false"/>
 <arcpath id="023" x="16384.0" y="3076.0" curvePoint="false"/>
 <arcpath id="024" x="16650.0" y="3132.0" curvePoint="false"/>
 <arcpath id="025" x="16650.0" y="3186.0" curvePoint="false"/>
 <arcpath id="026" x="16608.0" y="3242.0" curvePoint="false"/>
 <arcpath id="027" x="16608.0" y="3296.0" curvePoint="false"/>
 <arcpath id="028" x="16525.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="16522.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16522.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="16522.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="13944.0" y="3462.0" curvePoint="false"/>
 <arcpath id="003" x="13932.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14287.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="14293.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="14810.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="14810.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14810.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14810.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14640.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="14640.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14640.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14640.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="14557.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="14557.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14557.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="14554.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="13409.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="13409.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="14234.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="14234.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="14404.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="14404.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="14404.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="14404.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="14404.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="14404.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="14332.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="14332.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14557.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="14560.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="15257.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="15257.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14344.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="15257.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="15260.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15257.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="15257.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15239.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15239.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="15239.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="15239.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="15239.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="15239.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="15239.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="15239.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="15263.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="15263.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="15263.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="15260.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3125.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3134.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="15257.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="15260.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15260.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15263.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15059.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15059.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="14759.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="14759.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="14759.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="14759.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="14364.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="14364.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="14364.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="14364.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="14199.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="14199.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="14199.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="14199.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="14199.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="14199.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="13939.2" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="13932.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15260.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15257.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3134.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3125.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14287.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="14281.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="14256.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="14256.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14256.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14256.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14002.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="14002.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14002.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14002.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="13142.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="13142.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13142.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="13139.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="12984.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="12978.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13142.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="13145.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="13607.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="13607.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12978.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12987.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="14509.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="14512.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13607.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13607.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="14515.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="14512.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1747.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="14509.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="14512.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14512.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14515.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="14794.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="14794.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="14812.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="14812.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14512.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14509.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1747.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14812.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="14812.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="14812.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="14812.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14812.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="14809.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14338.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14332.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14812.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="14815.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14932.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14932.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14340.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14929.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14932.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14932.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14932.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14935.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14932.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3125.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3128.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3128.0" y="2542.0" curvePoint="false"/>
 <arcpath id="003" x="14929.0" y="2542.0" curvePoint="false"/>
 <arcpath id="004" x="14929.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="14932.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14932.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14935.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14274.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="14274.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="13519.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="13519.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="13738.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="13738.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="13839.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="13839.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="13839.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="13839.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="14159.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="14159.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="14159.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="14159.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="14159.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="14159.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="13934.4" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="13932.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14932.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14929.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14929.0" y="2542.0" curvePoint="false"/>
 <arcpath id="003" x="3128.0" y="2542.0" curvePoint="false"/>
 <arcpath id="004" x="3128.0" y="2582.0" curvePoint="false"/>
 <arcpath id="005" x="3125.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="14323.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="14037.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="14037.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2278.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="2278.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="14034.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="14037.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14037.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14040.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="13354.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="13354.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="13607.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="13607.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14037.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14034.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="2278.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="2278.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13607.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="13607.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="13607.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="13607.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13607.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="13610.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="13752.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="13752.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13607.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="13604.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="12332.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="12332.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13752.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="13755.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="12420.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="12417.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12332.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="12332.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="12414.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="12417.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2193.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2193.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="13537.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="13537.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="13523.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="13523.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="13354.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="13354.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="13239.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="13239.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="12999.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="12999.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="12901.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="12901.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="12950.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="12950.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="12420.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="12417.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12417.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="12414.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="12647.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="12647.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12417.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="12420.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="12950.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="12950.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="12901.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="12901.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="12999.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="12999.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="13239.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="13239.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="13354.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="13354.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="13523.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="13523.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="13537.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="13537.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="2193.0" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="2193.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12647.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12647.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="12647.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="12647.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12647.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="12650.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="12959.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="12959.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="12959.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="12959.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="12959.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="12959.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="13513.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="13513.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="13527.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="13527.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="13354.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="13354.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="16054.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="16057.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12647.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="12644.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="12484.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="12484.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="12502.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="12502.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16057.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16051.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="12850.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="12847.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12502.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="12499.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="12484.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="12484.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="12484.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="12484.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="12484.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="12484.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="12484.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="12484.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="12829.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="12829.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="12844.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="12847.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1595.2" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="12844.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="12847.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12847.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="12850.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="13699.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="13699.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="13699.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="13699.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="14019.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="14019.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="14019.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="14019.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="14019.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="14019.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="13924.8" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="13932.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12847.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="12844.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1595.2" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1588.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16057.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16057.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="13473.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="13467.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12502.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="12505.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="12569.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="12569.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="12569.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="12569.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="12569.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="12569.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="12569.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="12569.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="13034.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="13034.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="13467.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="13467.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2325.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2316.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1813.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1813.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="13461.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="13467.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13467.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="13467.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="13659.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="13659.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="13659.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="13659.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="13949.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="13949.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="13949.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="13949.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="13949.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="13949.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="13920.0" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="13932.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13467.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="13461.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="1813.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="1813.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="2316.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="2325.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="14335.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="14665.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="14665.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4048.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4048.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="14662.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="14665.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14665.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14668.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="13409.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="13409.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="13949.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="13949.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14665.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14662.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4048.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4048.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13949.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="13949.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="13928.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="13928.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13928.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="13925.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="12649.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="12649.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="12713.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="12713.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="12978.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="12978.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13928.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="13931.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="12892.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="12892.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12978.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12981.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="13604.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="13607.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12892.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="12892.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="12874.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="12874.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="13239.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="13239.0" y="1866.0" curvePoint="false"/>
 <arcpath id="006" x="13610.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="13607.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1741.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="13604.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="13607.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13607.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13610.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="13319.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="13319.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="13467.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="13467.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13607.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13604.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1741.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13467.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="13467.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="13642.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="13642.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13642.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="13645.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14326.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14332.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13642.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="13639.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="13182.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="13182.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14332.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14336.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="13223.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="13217.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13182.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="13182.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="13217.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="13217.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4187.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="4181.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="635.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="635.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="635.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="635.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="635.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="635.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="635.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="635.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="965.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="965.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="965.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="965.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="1145.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="1145.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="1145.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="1145.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="1145.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="1145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="1350.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="1350.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="13211.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="13217.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13217.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="13217.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="12794.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="12794.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="13084.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="13084.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="13728.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="13728.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="13769.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="13769.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="13769.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="13769.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="14089.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="14089.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="14089.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="14089.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="14089.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="14089.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="13929.6" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="13932.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13217.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="13211.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="1350.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="1350.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="1145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="1145.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="1145.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="1145.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="1145.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="1145.0" y="2032.0" curvePoint="false"/>
 <arcpath id="010" x="965.0" y="1976.0" curvePoint="false"/>
 <arcpath id="011" x="965.0" y="1922.0" curvePoint="false"/>
 <arcpath id="012" x="965.0" y="1866.0" curvePoint="false"/>
 <arcpath id="013" x="965.0" y="1812.0" curvePoint="false"/>
 <arcpath id="014" x="635.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="635.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="635.0" y="1646.0" curvePoint="false"/>
 <arcpath id="017" x="635.0" y="1592.0" curvePoint="false"/>
 <arcpath id="018" x="635.0" y="1536.0" curvePoint="false"/>
 <arcpath id="019" x="635.0" y="1482.0" curvePoint="false"/>
 <arcpath id="020" x="635.0" y="1426.0" curvePoint="false"/>
 <arcpath id="021" x="635.0" y="1372.0" curvePoint="false"/>
 <arcpath id="022" x="4181.0" y="1316.0" curvePoint="false"/>
 <arcpath id="023" x="4187.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13932.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="13929.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="13720.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="13717.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1585.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1455.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1455.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1455.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1455.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="1455.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="1455.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="1455.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="1455.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="1455.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="1455.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="13714.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="13717.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13717.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="13717.0" y="3626.0" curvePoint="false"/>
 <arcpath id="002" x="13717.0" y="3682.0" curvePoint="false"/>
 <arcpath id="003" x="13717.0" y="3705.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13717.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="13714.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="1455.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="1455.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="1455.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="1455.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="1455.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="1455.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="1455.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="1455.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="1455.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="1455.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="1585.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="1588.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13932.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="13935.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="14597.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="14597.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1696.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="2795.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="2795.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="2630.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="2630.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="2630.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="2630.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="2630.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="2630.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="2630.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="2630.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="14591.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="14597.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14597.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="14603.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="19561.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="19561.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="19561.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="19561.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="19561.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="19561.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="19561.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="19561.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="19561.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="19561.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="19561.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="19561.0" y="2912.0" curvePoint="false"/>
 <arcpath id="014" x="19561.0" y="2856.0" curvePoint="false"/>
 <arcpath id="015" x="19561.0" y="2802.0" curvePoint="false"/>
 <arcpath id="016" x="19561.0" y="2746.0" curvePoint="false"/>
 <arcpath id="017" x="19561.0" y="2692.0" curvePoint="false"/>
 <arcpath id="018" x="19561.0" y="2636.0" curvePoint="false"/>
 <arcpath id="019" x="19561.0" y="2582.0" curvePoint="false"/>
 <arcpath id="020" x="19561.0" y="2526.0" curvePoint="false"/>
 <arcpath id="021" x="19561.0" y="2472.0" curvePoint="false"/>
 <arcpath id="022" x="19561.0" y="2416.0" curvePoint="false"/>
 <arcpath id="023" x="19561.0" y="2362.0" curvePoint="false"/>
 <arcpath id="024" x="19561.0" y="2306.0" curvePoint="false"/>
 <arcpath id="025" x="19561.0" y="2252.0" curvePoint="false"/>
 <arcpath id="026" x="19561.0" y="2196.0" curvePoint="false"/>
 <arcpath id="027" x="19561.0" y="2142.0" curvePoint="false"/>
 <arcpath id="028" x="19561.0" y="2086.0" curvePoint="false"/>
 <arcpath id="029" x="19561.0" y="2032.0" curvePoint="false"/>
 <arcpath id="030" x="19561.0" y="1976.0" curvePoint="false"/>
 <arcpath id="031" x="19561.0" y="1922.0" curvePoint="false"/>
 <arcpath id="032" x="19561.0" y="1866.0" curvePoint="false"/>
 <arcpath id="033" x="19561.0" y="1812.0" curvePoint="false"/>
 <arcpath id="034" x="19561.0" y="1756.0" curvePoint="false"/>
 <arcpath id="035" x="19561.0" y="1702.0" curvePoint="false"/>
 <arcpath id="036" x="19561.0" y="1646.0" curvePoint="false"/>
 <arcpath id="037" x="19561.0" y="1592.0" curvePoint="false"/>
 <arcpath id="038" x="19561.0" y="1536.0" curvePoint="false"/>
 <arcpath id="039" x="19561.0" y="1482.0" curvePoint="false"/>
 <arcpath id="040" x="19561.0" y="1426.0" curvePoint="false"/>
 <arcpath id="041" x="19561.0" y="1372.0" curvePoint="false"/>
 <arcpath id="042" x="19561.0" y="1316.0" curvePoint="false"/>
 <arcpath id="043" x="19561.0" y="1262.0" curvePoint="false"/>
 <arcpath id="044" x="19561.0" y="1206.0" curvePoint="false"/>
 <arcpath id="045" x="19561.0" y="1152.0" curvePoint="false"/>
 <arcpath id="046" x="14341.0" y="1096.0" curvePoint="false"/>
 <arcpath id="047" x="14332.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14597.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="14591.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="2630.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="2630.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="2630.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="2630.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="2630.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="2630.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="2630.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="2630.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="2795.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="2795.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="1696.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13717.0" y="3705.0" curvePoint="false"/>
 <arcpath id="001" x="13717.0" y="3736.0" curvePoint="false"/>
 <arcpath id="002" x="13714.0" y="3792.0" curvePoint="false"/>
 <arcpath id="003" x="13717.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12117.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="12117.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="12099.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="12099.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="12099.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="12099.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="12099.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="12099.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="12099.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="12099.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="12099.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="12099.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="12099.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="12099.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="12099.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="12099.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="12099.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="12099.0" y="1976.0" curvePoint="false"/>
 <arcpath id="018" x="12264.0" y="2032.0" curvePoint="false"/>
 <arcpath id="019" x="12264.0" y="2086.0" curvePoint="false"/>
 <arcpath id="020" x="12264.0" y="2142.0" curvePoint="false"/>
 <arcpath id="021" x="12264.0" y="2196.0" curvePoint="false"/>
 <arcpath id="022" x="12264.0" y="2252.0" curvePoint="false"/>
 <arcpath id="023" x="12264.0" y="2306.0" curvePoint="false"/>
 <arcpath id="024" x="12264.0" y="2362.0" curvePoint="false"/>
 <arcpath id="025" x="12264.0" y="2416.0" curvePoint="false"/>
 <arcpath id="026" x="12264.0" y="2472.0" curvePoint="false"/>
 <arcpath id="027" x="12264.0" y="2526.0" curvePoint="false"/>
 <arcpath id="028" x="12264.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="12264.0" y="2636.0" curvePoint="false"/>
 <arcpath id="030" x="12669.0" y="2692.0" curvePoint="false"/>
 <arcpath id="031" x="12669.0" y="2746.0" curvePoint="false"/>
 <arcpath id="032" x="12669.0" y="2802.0" curvePoint="false"/>
 <arcpath id="033" x="12669.0" y="2856.0" curvePoint="false"/>
 <arcpath id="034" x="12669.0" y="2912.0" curvePoint="false"/>
 <arcpath id="035" x="12669.0" y="2966.0" curvePoint="false"/>
 <arcpath id="036" x="13319.0" y="3022.0" curvePoint="false"/>
 <arcpath id="037" x="13319.0" y="3076.0" curvePoint="false"/>
 <arcpath id="038" x="13319.0" y="3132.0" curvePoint="false"/>
 <arcpath id="039" x="13319.0" y="3186.0" curvePoint="false"/>
 <arcpath id="040" x="13319.0" y="3242.0" curvePoint="false"/>
 <arcpath id="041" x="13319.0" y="3296.0" curvePoint="false"/>
 <arcpath id="042" x="13319.0" y="3352.0" curvePoint="false"/>
 <arcpath id="043" x="13319.0" y="3406.0" curvePoint="false"/>
 <arcpath id="044" x="13319.0" y="3462.0" curvePoint="false"/>
 <arcpath id="045" x="13319.0" y="3516.0" curvePoint="false"/>
 <arcpath id="046" x="13929.0" y="3572.0" curvePoint="false"/>
 <arcpath id="047" x="13929.0" y="3626.0" curvePoint="false"/>
 <arcpath id="048" x="13887.0" y="3682.0" curvePoint="false"/>
 <arcpath id="049" x="13887.0" y="3736.0" curvePoint="false"/>
 <arcpath id="050" x="13720.0" y="3792.0" curvePoint="false"/>
 <arcpath id="051" x="13717.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to GKDefend.end" source="BallInterception.finish" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13717.0" y="3815.0" curvePoint="false"/>
 <arcpath id="001" x="13717.0" y="3846.0" curvePoint="false"/>
 <arcpath id="002" x="10850.0" y="3902.0" curvePoint="false"/>
 <arcpath id="003" x="10847.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.NOT_GKSeeBall" source="GKDefend.begin" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11142.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11145.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11217.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11217.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall" source="NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3431.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3431.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="12009.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="12009.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="12009.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="12009.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="12009.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="12009.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="12009.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="12009.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="12009.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="12009.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="12009.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="12009.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="12009.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="12009.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="12009.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="12009.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="12009.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="12009.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="12009.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="12009.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="12009.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="12009.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="12009.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="12009.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="12009.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="12009.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="12009.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="12009.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="12009.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="12009.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="12009.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="12009.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="11220.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="11217.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall.held" source="GKDefend.when.NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11217.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11214.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="10537.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="10537.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to NOT_GKSeeBall" source="GKDefend.when.NOT_GKSeeBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11217.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="11220.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="12009.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="12009.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="12009.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="12009.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="12009.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="12009.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="12009.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="12009.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="12009.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="12009.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="12009.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="12009.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="12009.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="12009.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="12009.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="12009.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="12009.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="12009.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="12009.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="12009.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="12009.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="12009.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="12009.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="12009.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="12009.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="12009.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="12009.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="12009.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="12009.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="12009.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="12009.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="12009.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="3431.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="3431.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall.held to GKDefend.start.Go2HomePosition" source="GKDefend.when.NOT_GKSeeBall.held" target="GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10537.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="10537.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="10537.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="10537.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to action.Go2HomePosition" source="GKDefend.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10537.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10540.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="10679.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="10679.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="10679.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="10679.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="10734.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="10734.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="10879.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="10879.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="10879.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="10879.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="10164.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="10164.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="10249.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="10249.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="12972.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="12978.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to GKDefend.Go2HomePosition.running" source="GKDefend.start.Go2HomePosition" target="GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10537.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="10534.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="9932.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="9932.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to GKDefend.stop.Go2HomePosition" source="action.Go2HomePosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12978.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12975.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="10460.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="10457.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.Go2HomePosition.running to GKDefend.stop.Go2HomePosition" source="GKDefend.Go2HomePosition.running" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9932.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="9932.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="9914.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="9914.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="9914.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="9914.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="10049.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="10049.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="10049.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="10049.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="10114.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="10114.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="10199.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="10199.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="10439.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="10439.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="10454.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="10457.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKDefend.stop.Go2HomePosition" source="GKInPosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1738.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="1735.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="10454.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="10457.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKDefend.end" source="GKDefend.stop.Go2HomePosition" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10457.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="10460.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="10009.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="10009.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="10009.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="10009.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="10009.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="10009.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="10009.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="10009.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="10009.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="10009.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="10009.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="10009.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="10384.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="10384.0" y="2746.0" curvePoint="false"/>
 <arcpath id="016" x="10384.0" y="2802.0" curvePoint="false"/>
 <arcpath id="017" x="10384.0" y="2856.0" curvePoint="false"/>
 <arcpath id="018" x="10384.0" y="2912.0" curvePoint="false"/>
 <arcpath id="019" x="10384.0" y="2966.0" curvePoint="false"/>
 <arcpath id="020" x="10384.0" y="3022.0" curvePoint="false"/>
 <arcpath id="021" x="10384.0" y="3076.0" curvePoint="false"/>
 <arcpath id="022" x="10384.0" y="3132.0" curvePoint="false"/>
 <arcpath id="023" x="10384.0" y="3186.0" curvePoint="false"/>
 <arcpath id="024" x="10384.0" y="3242.0" curvePoint="false"/>
 <arcpath id="025" x="10384.0" y="3296.0" curvePoint="false"/>
 <arcpath id="026" x="10384.0" y="3352.0" curvePoint="false"/>
 <arcpath id="027" x="10384.0" y="3406.0" curvePoint="false"/>
 <arcpath id="028" x="10384.0" y="3462.0" curvePoint="false"/>
 <arcpath id="029" x="10384.0" y="3516.0" curvePoint="false"/>
 <arcpath id="030" x="10384.0" y="3572.0" curvePoint="false"/>
 <arcpath id="031" x="10384.0" y="3626.0" curvePoint="false"/>
 <arcpath id="032" x="10384.0" y="3682.0" curvePoint="false"/>
 <arcpath id="033" x="10384.0" y="3736.0" curvePoint="false"/>
 <arcpath id="034" x="10384.0" y="3792.0" curvePoint="false"/>
 <arcpath id="035" x="10384.0" y="3846.0" curvePoint="false"/>
 <arcpath id="036" x="10844.0" y="3902.0" curvePoint="false"/>
 <arcpath id="037" x="10847.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKInPosition" source="GKDefend.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10457.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="10454.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1735.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1738.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.end to GKDefend.finish" source="GKDefend.end" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10847.0" y="3925.0" curvePoint="false"/>
 <arcpath id="001" x="10847.0" y="3956.0" curvePoint="false"/>
 <arcpath id="002" x="10790.0" y="4012.0" curvePoint="false"/>
 <arcpath id="003" x="10787.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="task.GKDefend to GKDefend.finish" source="task.GKDefend" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9737.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="9737.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="9719.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="9719.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="9719.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="9719.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="9719.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="9719.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="9719.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="9719.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="9719.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="9719.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="9719.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="9719.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="9719.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="9719.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="9719.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="9719.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="9719.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="9719.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="9719.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="9719.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="9719.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="9719.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="9719.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="9719.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="9719.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="9719.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="9719.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="9719.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="9719.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="9719.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="9719.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="9719.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="9719.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="9719.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="9764.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="9764.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="10319.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="10319.0" y="2746.0" curvePoint="false"/>
 <arcpath id="040" x="10319.0" y="2802.0" curvePoint="false"/>
 <arcpath id="041" x="10319.0" y="2856.0" curvePoint="false"/>
 <arcpath id="042" x="10319.0" y="2912.0" curvePoint="false"/>
 <arcpath id="043" x="10319.0" y="2966.0" curvePoint="false"/>
 <arcpath id="044" x="10319.0" y="3022.0" curvePoint="false"/>
 <arcpath id="045" x="10319.0" y="3076.0" curvePoint="false"/>
 <arcpath id="046" x="10319.0" y="3132.0" curvePoint="false"/>
 <arcpath id="047" x="10319.0" y="3186.0" curvePoint="false"/>
 <arcpath id="048" x="10319.0" y="3242.0" curvePoint="false"/>
 <arcpath id="049" x="10319.0" y="3296.0" curvePoint="false"/>
 <arcpath id="050" x="10319.0" y="3352.0" curvePoint="false"/>
 <arcpath id="051" x="10319.0" y="3406.0" curvePoint="false"/>
 <arcpath id="052" x="10319.0" y="3462.0" curvePoint="false"/>
 <arcpath id="053" x="10319.0" y="3516.0" curvePoint="false"/>
 <arcpath id="054" x="10319.0" y="3572.0" curvePoint="false"/>
 <arcpath id="055" x="10319.0" y="3626.0" curvePoint="false"/>
 <arcpath id="056" x="10319.0" y="3682.0" curvePoint="false"/>
 <arcpath id="057" x="10319.0" y="3736.0" curvePoint="false"/>
 <arcpath id="058" x="10319.0" y="3792.0" curvePoint="false"/>
 <arcpath id="059" x="10319.0" y="3846.0" curvePoint="false"/>
 <arcpath id="060" x="10319.0" y="3902.0" curvePoint="false"/>
 <arcpath id="061" x="10319.0" y="3956.0" curvePoint="false"/>
 <arcpath id="062" x="10784.0" y="4012.0" curvePoint="false"/>
 <arcpath id="063" x="10787.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.finish to GKTask.loop" source="GKDefend.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10787.0" y="4035.0" curvePoint="false"/>
 <arcpath id="001" x="10787.0" y="4066.0" curvePoint="false"/>
 <arcpath id="002" x="8454.0" y="4122.0" curvePoint="false"/>
 <arcpath id="003" x="8457.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.GKHasBall" source="GKTask.begin" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8637.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="8631.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="7664.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="7664.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="7727.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="7727.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to GKTask.when.GKHasBall" source="GKHasBall" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1588.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1590.4" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="8164.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="8164.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="8164.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="8164.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="7969.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="7969.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="7969.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="7969.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="7969.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="7969.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="7969.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="7969.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="7969.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="7969.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="7969.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="7969.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="7799.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="7799.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="7799.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="7799.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="7799.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="7799.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="7799.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="7799.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="7799.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="7799.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="7799.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="7799.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="7799.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="7799.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="7799.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="7799.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="7799.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="7799.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="7619.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="7619.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="7619.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="7619.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="7619.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="7619.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="7619.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="7619.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="7554.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="7554.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="7554.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="7554.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="7724.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="7727.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKTask.when.GKHasBall.held" source="GKTask.when.GKHasBall" target="GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7727.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="7730.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="8895.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="8895.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKHasBall" source="GKTask.when.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7727.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="7724.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="7554.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="7554.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="7554.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="7554.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="7619.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="7619.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="7619.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="7619.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="7619.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="7619.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="7619.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="7619.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="7799.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="7799.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="7799.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="7799.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="7799.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="7799.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="7799.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="7799.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="7799.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="7799.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="7799.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="7799.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="7799.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="7799.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="7799.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="7799.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="7799.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="7799.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="7969.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="7969.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="7969.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="7969.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="7969.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="7969.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="7969.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="7969.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="7969.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="7969.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="7969.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="7969.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="8164.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="8164.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="8164.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="8164.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="1590.4" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="1588.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall.held to GKTask.call.DistributeBall2Teammates" source="GKTask.when.GKHasBall.held" target="GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8895.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="8895.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="8825.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="8825.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to task.DistributeBall2Teammates" source="GKTask.call.DistributeBall2Teammates" target="task.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8825.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8822.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="17800.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="17800.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to DistributeBall2Teammates.begin" source="GKTask.call.DistributeBall2Teammates" target="DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8825.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8828.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="19010.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="19010.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.begin to DistributeBall2Teammates.start.KickBall" source="DistributeBall2Teammates.begin" target="DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19010.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="19010.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="19050.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="19050.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to action.KickBall" source="DistributeBall2Teammates.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19050.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="19053.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="19612.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="19612.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="19317.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="19317.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="18652.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="18652.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="18652.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="18652.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="18832.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="18832.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="18992.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="18992.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="19067.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="19067.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="19067.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="19067.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="18447.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="18447.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="18582.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="18582.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="19207.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="19207.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="19432.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="19432.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="19432.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="19432.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="19172.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="19172.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="19102.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="19102.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="19397.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="19397.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="19542.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="19542.0" y="2636.0" curvePoint="false"/>
 <arcpath id="036" x="16955.0" y="2692.0" curvePoint="false"/>
 <arcpath id="037" x="16952.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to DistributeBall2Teammates.KickBall.running" source="DistributeBall2Teammates.start.KickBall" target="DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19050.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="19047.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="19295.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="19295.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to DistributeBall2Teammates.stop.KickBall" source="action.KickBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16952.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="16958.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="19257.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="19260.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.KickBall.running to DistributeBall2Teammates.stop.KickBall" source="DistributeBall2Teammates.KickBall.running" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19295.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="19295.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="19277.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="19277.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="18547.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="18547.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="18547.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="18547.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="18782.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="18782.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="18947.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="18947.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="18947.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="18947.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="18947.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="18947.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="18357.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="18357.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="18512.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="18512.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="19137.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="19137.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="19362.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="19362.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="19362.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="19362.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="19102.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="19102.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="18867.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="18867.0" y="2416.0" curvePoint="false"/>
 <arcpath id="030" x="19242.0" y="2472.0" curvePoint="false"/>
 <arcpath id="031" x="19242.0" y="2526.0" curvePoint="false"/>
 <arcpath id="032" x="19472.0" y="2582.0" curvePoint="false"/>
 <arcpath id="033" x="19472.0" y="2636.0" curvePoint="false"/>
 <arcpath id="034" x="19317.0" y="2692.0" curvePoint="false"/>
 <arcpath id="035" x="19317.0" y="2746.0" curvePoint="false"/>
 <arcpath id="036" x="19263.0" y="2802.0" curvePoint="false"/>
 <arcpath id="037" x="19260.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to DistributeBall2Teammates.stop.KickBall" source="NOT_GKHasBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1699.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1711.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="19257.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="19260.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to DistributeBall2Teammates.end" source="DistributeBall2Teammates.stop.KickBall" target="DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19260.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="19263.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="18737.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="18737.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="18670.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="18670.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to NOT_GKHasBall" source="DistributeBall2Teammates.stop.KickBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19260.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="19257.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1711.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1699.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.end to DistributeBall2Teammates.finish" source="DistributeBall2Teammates.end" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="18670.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="18670.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="18638.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="18635.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="task.DistributeBall2Teammates to DistributeBall2Teammates.finish" source="task.DistributeBall2Teammates" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17800.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="17800.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="17782.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="17782.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="17782.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="17782.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="17782.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="17782.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="17902.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="17902.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="17902.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="17902.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="17902.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="17902.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="17902.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="17902.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="17902.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="17902.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="17902.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="17902.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="17902.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="17902.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="17902.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="17902.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="17902.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="17902.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="18072.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="18072.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="18072.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="18072.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="18072.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="18072.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="18072.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="18072.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="18072.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="18072.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="18072.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="18072.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="18267.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="18267.0" y="2746.0" curvePoint="false"/>
 <arcpath id="040" x="18267.0" y="2802.0" curvePoint="false"/>
 <arcpath id="041" x="18267.0" y="2856.0" curvePoint="false"/>
 <arcpath id="042" x="18697.0" y="2912.0" curvePoint="false"/>
 <arcpath id="043" x="18697.0" y="2966.0" curvePoint="false"/>
 <arcpath id="044" x="18582.0" y="3022.0" curvePoint="false"/>
 <arcpath id="045" x="18582.0" y="3076.0" curvePoint="false"/>
 <arcpath id="046" x="18632.0" y="3132.0" curvePoint="false"/>
 <arcpath id="047" x="18635.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.finish to GKTask.loop" source="DistributeBall2Teammates.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="18635.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="18635.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="18617.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="18617.0" y="3296.0" curvePoint="false"/>
 <arcpath id="004" x="18617.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="18617.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="18617.0" y="3462.0" curvePoint="false"/>
 <arcpath id="007" x="18617.0" y="3516.0" curvePoint="false"/>
 <arcpath id="008" x="18912.0" y="3572.0" curvePoint="false"/>
 <arcpath id="009" x="18912.0" y="3626.0" curvePoint="false"/>
 <arcpath id="010" x="18912.0" y="3682.0" curvePoint="false"/>
 <arcpath id="011" x="18912.0" y="3736.0" curvePoint="false"/>
 <arcpath id="012" x="18912.0" y="3792.0" curvePoint="false"/>
 <arcpath id="013" x="18912.0" y="3846.0" curvePoint="false"/>
 <arcpath id="014" x="18912.0" y="3902.0" curvePoint="false"/>
 <arcpath id="015" x="18912.0" y="3956.0" curvePoint="false"/>
 <arcpath id="016" x="18912.0" y="4012.0" curvePoint="false"/>
 <arcpath id="017" x="18912.0" y="4066.0" curvePoint="false"/>
 <arcpath id="018" x="8460.0" y="4122.0" curvePoint="false"/>
 <arcpath id="019" x="8457.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.exit" source="GKTask.loop" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8457.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="8454.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="8407.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="8407.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GameOver to GKTask.loop.exit" source="GameOver" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1783.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="1786.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="8404.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="8407.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GKTask.after.loop" source="GKTask.loop.exit" target="GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8407.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="8410.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="8324.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="8324.0" y="4396.0" curvePoint="false"/>
 <arcpath id="004" x="8342.0" y="4452.0" curvePoint="false"/>
 <arcpath id="005" x="8342.0" y="4475.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GameOver" source="GKTask.loop.exit" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8407.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="8404.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="1786.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="1783.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.again" source="GKTask.loop" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8457.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="8460.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="8564.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="8567.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GKTask.loop.again" source="NOT_GameOver" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1887.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="1890.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="8567.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="8567.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to GKTask.begin" source="GKTask.loop.again" target="GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8567.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="8570.0" y="4232.0" curvePoint="false"/>
 <arcpath id="002" x="19627.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="19627.0" y="4122.0" curvePoint="false"/>
 <arcpath id="004" x="19627.0" y="4066.0" curvePoint="false"/>
 <arcpath id="005" x="19627.0" y="4012.0" curvePoint="false"/>
 <arcpath id="006" x="19627.0" y="3956.0" curvePoint="false"/>
 <arcpath id="007" x="19627.0" y="3902.0" curvePoint="false"/>
 <arcpath id="008" x="19627.0" y="3846.0" curvePoint="false"/>
 <arcpath id="009" x="19627.0" y="3792.0" curvePoint="false"/>
 <arcpath id="010" x="19627.0" y="3736.0" curvePoint="false"/>
 <arcpath id="011" x="19627.0" y="3682.0" curvePoint="false"/>
 <arcpath id="012" x="19627.0" y="3626.0" curvePoint="false"/>
 <arcpath id="013" x="19627.0" y="3572.0" curvePoint="false"/>
 <arcpath id="014" x="19627.0" y="3516.0" curvePoint="false"/>
 <arcpath id="015" x="19627.0" y="3462.0" curvePoint="false"/>
 <arcpath id="016" x="19627.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="19627.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="19627.0" y="3296.0" curvePoint="false"/>
 <arcpath id="019" x="19627.0" y="3242.0" curvePoint="false"/>
 <arcpath id="020" x="19627.0" y="3186.0" curvePoint="false"/>
 <arcpath id="021" x="19627.0" y="3132.0" curvePoint="false"/>
 <arcpath id="022" x="19627.0" y="3076.0" curvePoint="false"/>
 <arcpath id="023" x="19627.0" y="3022.0" curvePoint="false"/>
 <arcpath id="024" x="19627.0" y="2966.0" curvePoint="false"/>
 <arcpath id="025" x="19627.0" y="2912.0" curvePoint="false"/>
 <arcpath id="026" x="19627.0" y="2856.0" curvePoint="false"/>
 <arcpath id="027" x="19627.0" y="2802.0" curvePoint="false"/>
 <arcpath id="028" x="19627.0" y="2746.0" curvePoint="false"/>
 <arcpath id="029" x="19627.0" y="2692.0" curvePoint="false"/>
 <arcpath id="030" x="19627.0" y="2636.0" curvePoint="false"/>
 <arcpath id="031" x="19627.0" y="2582.0" curvePoint="false"/>
 <arcpath id="032" x="19627.0" y="2526.0" curvePoint="false"/>
 <arcpath id="033" x="19627.0" y="2472.0" curvePoint="false"/>
 <arcpath id="034" x="19627.0" y="2416.0" curvePoint="false"/>
 <arcpath id="035" x="19627.0" y="2362.0" curvePoint="false"/>
 <arcpath id="036" x="19627.0" y="2306.0" curvePoint="false"/>
 <arcpath id="037" x="19627.0" y="2252.0" curvePoint="false"/>
 <arcpath id="038" x="19627.0" y="2196.0" curvePoint="false"/>
 <arcpath id="039" x="19627.0" y="2142.0" curvePoint="false"/>
 <arcpath id="040" x="19627.0" y="2086.0" curvePoint="false"/>
 <arcpath id="041" x="19627.0" y="2032.0" curvePoint="false"/>
 <arcpath id="042" x="19627.0" y="1976.0" curvePoint="false"/>
 <arcpath id="043" x="19627.0" y="1922.0" curvePoint="false"/>
 <arcpath id="044" x="19627.0" y="1866.0" curvePoint="false"/>
 <arcpath id="045" x="19627.0" y="1812.0" curvePoint="false"/>
 <arcpath id="046" x="19627.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="19627.0" y="1702.0" curvePoint="false"/>
 <arcpath id="048" x="19627.0" y="1646.0" curvePoint="false"/>
 <arcpath id="049" x="19627.0" y="1592.0" curvePoint="false"/>
 <arcpath id="050" x="19627.0" y="1536.0" curvePoint="false"/>
 <arcpath id="051" x="19627.0" y="1482.0" curvePoint="false"/>
 <arcpath id="052" x="19627.0" y="1426.0" curvePoint="false"/>
 <arcpath id="053" x="19627.0" y="1372.0" curvePoint="false"/>
 <arcpath id="054" x="19627.0" y="1316.0" curvePoint="false"/>
 <arcpath id="055" x="19627.0" y="1262.0" curvePoint="false"/>
 <arcpath id="056" x="19627.0" y="1206.0" curvePoint="false"/>
 <arcpath id="057" x="19627.0" y="1152.0" curvePoint="false"/>
 <arcpath id="058" x="19627.0" y="1096.0" curvePoint="false"/>
 <arcpath id="059" x="19627.0" y="1042.0" curvePoint="false"/>
 <arcpath id="060" x="19627.0" y="986.0" curvePoint="false"/>
 <arcpath id="061" x="19627.0" y="932.0" curvePoint="false"/>
 <arcpath id="062" x="19627.0" y="876.0" curvePoint="false"/>
 <arcpath id="063" x="19627.0" y="822.0" curvePoint="false"/>
 <arcpath id="064" x="19627.0" y="766.0" curvePoint="false"/>
 <arcpath id="065" x="19627.0" y="712.0" curvePoint="false"/>
 <arcpath id="066" x="19627.0" y="656.0" curvePoint="false"/>
 <arcpath id="067" x="19627.0" y="602.0" curvePoint="false"/>
 <arcpath id="068" x="19627.0" y="546.0" curvePoint="false"/>
 <arcpath id="069" x="19627.0" y="492.0" curvePoint="false"/>
 <arcpath id="070" x="19627.0" y="436.0" curvePoint="false"/>
 <arcpath id="071" x="19627.0" y="382.0" curvePoint="false"/>
 <arcpath id="072" x="19627.0" y="326.0" curvePoint="false"/>
 <arcpath id="073" x="19627.0" y="272.0" curvePoint="false"/>
 <arcpath id="074" x="19627.0" y="216.0" curvePoint="false"/>
 <arcpath id="075" x="19627.0" y="162.0" curvePoint="false"/>
 <arcpath id="076" x="8643.0" y="106.0" curvePoint="false"/>
 <arcpath id="077" x="8637.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to NOT_GameOver" source="GKTask.loop.again" target="NOT_GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8567.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="8567.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="1890.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="1887.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.after.loop to GKTask.call.GKStop" source="GKTask.after.loop" target="GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8342.0" y="4475.0" curvePoint="false"/>
 <arcpath id="001" x="8342.0" y="4506.0" curvePoint="false"/>
 <arcpath id="002" x="8342.0" y="4562.0" curvePoint="false"/>
 <arcpath id="003" x="8342.0" y="4585.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to task.GKStop" source="GKTask.call.GKStop" target="task.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8342.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="8339.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="19720.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="19720.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to GKStop.begin" source="GKTask.call.GKStop" target="GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8342.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="8345.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="20455.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="20455.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKStop.begin to GKStop.start.StopGK" source="GKStop.begin" target="GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20455.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="20455.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="20455.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="20455.0" y="4805.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to action.StopGK" source="GKStop.start.StopGK" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20455.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="20458.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="20500.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="20500.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to GKStop.StopGK.running" source="GKStop.start.StopGK" target="GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20455.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="20452.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="19760.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="19760.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to GKStop.stop.StopGK" source="action.StopGK" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20500.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="20503.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="20458.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="20455.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.StopGK.running to GKStop.stop.StopGK" source="GKStop.StopGK.running" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19760.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="19760.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="20452.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="20455.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStop.stop.StopGK" source="GKStopped" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1473.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="1479.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="20452.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="20455.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStop.end" source="GKStop.stop.StopGK" target="GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20455.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="20458.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="20437.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="20437.0" y="5166.0" curvePoint="false"/>
 <arcpath id="004" x="20455.0" y="5222.0" curvePoint="false"/>
 <arcpath id="005" x="20455.0" y="5245.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStopped" source="GKStop.stop.StopGK" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20455.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="20452.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="1479.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="1473.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKStop.end to GKStop.finish" source="GKStop.end" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20455.0" y="5245.0" curvePoint="false"/>
 <arcpath id="001" x="20455.0" y="5276.0" curvePoint="false"/>
 <arcpath id="002" x="20418.0" y="5332.0" curvePoint="false"/>
 <arcpath id="003" x="20415.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="task.GKStop to GKStop.finish" source="task.GKStop" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19720.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="19720.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="19702.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="19702.0" y="4836.0" curvePoint="false"/>
 <arcpath id="004" x="19702.0" y="4892.0" curvePoint="false"/>
 <arcpath id="005" x="19702.0" y="4946.0" curvePoint="false"/>
 <arcpath id="006" x="19702.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="19702.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="19702.0" y="5112.0" curvePoint="false"/>
 <arcpath id="009" x="19702.0" y="5166.0" curvePoint="false"/>
 <arcpath id="010" x="19702.0" y="5222.0" curvePoint="false"/>
 <arcpath id="011" x="19702.0" y="5276.0" curvePoint="false"/>
 <arcpath id="012" x="20412.0" y="5332.0" curvePoint="false"/>
 <arcpath id="013" x="20415.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="GKStop.finish to GKTask.end" source="GKStop.finish" target="GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20415.0" y="5355.0" curvePoint="false"/>
 <arcpath id="001" x="20415.0" y="5386.0" curvePoint="false"/>
 <arcpath id="002" x="8342.0" y="5442.0" curvePoint="false"/>
 <arcpath id="003" x="8342.0" y="5465.0" curvePoint="false"/>
</arc>
<arc id="GKTask.end to GKTask.finish" source="GKTask.end" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8342.0" y="5465.0" curvePoint="false"/>
 <arcpath id="001" x="8342.0" y="5496.0" curvePoint="false"/>
 <arcpath id="002" x="7460.0" y="5552.0" curvePoint="false"/>
 <arcpath id="003" x="7457.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="task.GKTask to GKTask.finish" source="task.GKTask" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7457.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="7457.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="7439.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="7439.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="7439.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="7439.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="7439.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="7439.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="7439.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="7439.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="7439.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="7439.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="7439.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="7439.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="7439.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="7439.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="7439.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="7439.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="7439.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="7439.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="7439.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="7439.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="7439.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="7439.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="7439.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="7439.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="7439.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="7439.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="7439.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="7439.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="7439.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="7439.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="7439.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="7439.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="7439.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="7439.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="7439.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="7439.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="7439.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="7439.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="7439.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="7439.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="7439.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="7439.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="7439.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="7439.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="7439.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="7439.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="7439.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="7439.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="7439.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="7439.0" y="2856.0" curvePoint="false"/>
 <arcpath id="052" x="7439.0" y="2912.0" curvePoint="false"/>
 <arcpath id="053" x="7439.0" y="2966.0" curvePoint="false"/>
 <arcpath id="054" x="7439.0" y="3022.0" curvePoint="false"/>
 <arcpath id="055" x="7439.0" y="3076.0" curvePoint="false"/>
 <arcpath id="056" x="7439.0" y="3132.0" curvePoint="false"/>
 <arcpath id="057" x="7439.0" y="3186.0" curvePoint="false"/>
 <arcpath id="058" x="7439.0" y="3242.0" curvePoint="false"/>
 <arcpath id="059" x="7439.0" y="3296.0" curvePoint="false"/>
 <arcpath id="060" x="7439.0" y="3352.0" curvePoint="false"/>
 <arcpath id="061" x="7439.0" y="3406.0" curvePoint="false"/>
 <arcpath id="062" x="7439.0" y="3462.0" curvePoint="false"/>
 <arcpath id="063" x="7439.0" y="3516.0" curvePoint="false"/>
 <arcpath id="064" x="7439.0" y="3572.0" curvePoint="false"/>
 <arcpath id="065" x="7439.0" y="3626.0" curvePoint="false"/>
 <arcpath id="066" x="7439.0" y="3682.0" curvePoint="false"/>
 <arcpath id="067" x="7439.0" y="3736.0" curvePoint="false"/>
 <arcpath id="068" x="7439.0" y="3792.0" curvePoint="false"/>
 <arcpath id="069" x="7439.0" y="3846.0" curvePoint="false"/>
 <arcpath id="070" x="7439.0" y="3902.0" curvePoint="false"/>
 <arcpath id="071" x="7439.0" y="3956.0" curvePoint="false"/>
 <arcpath id="072" x="7439.0" y="4012.0" curvePoint="false"/>
 <arcpath id="073" x="7439.0" y="4066.0" curvePoint="false"/>
 <arcpath id="074" x="7439.0" y="4122.0" curvePoint="false"/>
 <arcpath id="075" x="7439.0" y="4176.0" curvePoint="false"/>
 <arcpath id="076" x="7439.0" y="4232.0" curvePoint="false"/>
 <arcpath id="077" x="7439.0" y="4286.0" curvePoint="false"/>
 <arcpath id="078" x="7439.0" y="4342.0" curvePoint="false"/>
 <arcpath id="079" x="7439.0" y="4396.0" curvePoint="false"/>
 <arcpath id="080" x="7439.0" y="4452.0" curvePoint="false"/>
 <arcpath id="081" x="7439.0" y="4506.0" curvePoint="false"/>
 <arcpath id="082" x="7439.0" y="4562.0" curvePoint="false"/>
 <arcpath id="083" x="7439.0" y="4616.0" curvePoint="false"/>
 <arcpath id="084" x="7439.0" y="4672.0" curvePoint="false"/>
 <arcpath id="085" x="7439.0" y="4726.0" curvePoint="false"/>
 <arcpath id="086" x="7439.0" y="4782.0" curvePoint="false"/>
 <arcpath id="087" x="7439.0" y="4836.0" curvePoint="false"/>
 <arcpath id="088" x="7439.0" y="4892.0" curvePoint="false"/>
 <arcpath id="089" x="7439.0" y="4946.0" curvePoint="false"/>
 <arcpath id="090" x="7439.0" y="5002.0" curvePoint="false"/>
 <arcpath id="091" x="7439.0" y="5056.0" curvePoint="false"/>
 <arcpath id="092" x="7439.0" y="5112.0" curvePoint="false"/>
 <arcpath id="093" x="7439.0" y="5166.0" curvePoint="false"/>
 <arcpath id="094" x="7439.0" y="5222.0" curvePoint="false"/>
 <arcpath id="095" x="7439.0" y="5276.0" curvePoint="false"/>
 <arcpath id="096" x="7439.0" y="5332.0" curvePoint="false"/>
 <arcpath id="097" x="7439.0" y="5386.0" curvePoint="false"/>
 <arcpath id="098" x="7439.0" y="5442.0" curvePoint="false"/>
 <arcpath id="099" x="7439.0" y="5496.0" curvePoint="false"/>
 <arcpath id="100" x="7454.0" y="5552.0" curvePoint="false"/>
 <arcpath id="101" x="7457.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="GKTask.finish to plan.done" source="GKTask.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7457.0" y="5575.0" curvePoint="false"/>
 <arcpath id="001" x="7457.0" y="5606.0" curvePoint="false"/>
 <arcpath id="002" x="7457.0" y="5662.0" curvePoint="false"/>
 <arcpath id="003" x="7457.0" y="5685.0" curvePoint="false"/>
</arc>
</net>
</pnml>

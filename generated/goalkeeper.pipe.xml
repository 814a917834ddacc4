<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.GKTask" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="6748.0" y="170.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="6866.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="3568.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="3721.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="4248.0" y="2590.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="4415.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="5608.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="5747.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="3408.0" y="170.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="3561.0" y="170.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="5928.0" y="2590.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="6053.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="2588.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="2692.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="2824.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="2963.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="3760.0" y="2590.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="3913.0" y="2590.0"/></graphics>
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
 <graphics><position x="3468.0" y="2590.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="3600.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="2728.0" y="2920.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="2839.0" y="2920.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="2968.0" y="2040.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="3100.0" y="2040.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="2628.0" y="5120.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="2739.0" y="5120.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GameStart">
 <graphics><position x="3168.0" y="170.0"/></graphics>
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
 <graphics><position x="3028.0" y="4350.0"/></graphics>
 <name><value>predicate.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GameOver">
 <graphics><position x="3132.0" y="4350.0"/></graphics>
 <name><value>predicate.NOT_GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="4610.0" y="2590.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKSeeBall">
 <graphics><position x="4721.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CloseTheShotAngle">
 <graphics><position x="15357.0" y="2370.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="14807.0" y="2700.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="13867.0" y="2700.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="15128.0" y="2370.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="13647.0" y="1820.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="14387.0" y="1600.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.StopGK">
 <graphics><position x="14007.0" y="4900.0"/></graphics>
 <name><value>action.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKTask">
 <graphics><position x="11327.0" y="60.0"/></graphics>
 <name><value>task.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.begin">
 <graphics><position x="14607.0" y="60.0"/></graphics>
 <name><value>GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="plan.done">
 <graphics><position x="11327.0" y="5670.0"/></graphics>
 <name><value>plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.end">
 <graphics><position x="13907.0" y="5450.0"/></graphics>
 <name><value>GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.after.loop">
 <graphics><position x="13907.0" y="4460.0"/></graphics>
 <name><value>GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.loop">
 <graphics><position x="14127.0" y="4130.0"/></graphics>
 <name><value>GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="14607.0" y="390.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKDefend">
 <graphics><position x="11727.0" y="610.0"/></graphics>
 <name><value>task.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.begin">
 <graphics><position x="14785.0" y="610.0"/></graphics>
 <name><value>GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.end">
 <graphics><position x="14247.0" y="3910.0"/></graphics>
 <name><value>GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.GKSeeBall.held">
 <graphics><position x="14567.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.BallInterception">
 <graphics><position x="12047.0" y="1050.0"/></graphics>
 <name><value>task.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.begin">
 <graphics><position x="14787.0" y="1050.0"/></graphics>
 <name><value>BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.end">
 <graphics><position x="14367.0" y="3690.0"/></graphics>
 <name><value>BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.loop">
 <graphics><position x="14507.0" y="3470.0"/></graphics>
 <name><value>BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="14997.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="14937.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.LeaveGoal">
 <graphics><position x="12727.0" y="1820.0"/></graphics>
 <name><value>task.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.begin">
 <graphics><position x="15287.0" y="1820.0"/></graphics>
 <name><value>LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.end">
 <graphics><position x="14387.0" y="3250.0"/></graphics>
 <name><value>LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.loop">
 <graphics><position x="14667.0" y="3030.0"/></graphics>
 <name><value>LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="15067.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="14567.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="14545.0" y="2150.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="14870.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickBall.running">
 <graphics><position x="15067.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="14266.0" y="2370.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="LeaveGoal.CatchBall.running">
 <graphics><position x="14427.0" y="2700.0"/></graphics>
 <name><value>LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="15264.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running">
 <graphics><position x="16687.0" y="1820.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="14606.0" y="1600.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition">
 <graphics><position x="15387.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running">
 <graphics><position x="14287.0" y="1820.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="15627.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="14287.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.GoTowardsTheBall">
 <graphics><position x="13207.0" y="1820.0"/></graphics>
 <name><value>BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.GoTowardsTheBall.running">
 <graphics><position x="12667.0" y="1600.0"/></graphics>
 <name><value>BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.CatchBall.running">
 <graphics><position x="12867.0" y="2150.0"/></graphics>
 <name><value>BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.when.BallInOffGoal.held">
 <graphics><position x="14639.0" y="1380.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.after.Go2HomePosition_2">
 <graphics><position x="14207.0" y="2150.0"/></graphics>
 <name><value>BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.Go2HomePosition.running_2">
 <graphics><position x="13587.0" y="1600.0"/></graphics>
 <name><value>BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="13907.0" y="2370.0"/></graphics>
 <name><value>BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="13487.0" y="830.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKDefend.Go2HomePosition.running">
 <graphics><position x="12267.0" y="1050.0"/></graphics>
 <name><value>GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKTask.when.GKHasBall.held">
 <graphics><position x="14865.0" y="390.0"/></graphics>
 <name><value>GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.DistributeBall2Teammates">
 <graphics><position x="11876.0" y="610.0"/></graphics>
 <name><value>task.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.begin">
 <graphics><position x="14527.0" y="610.0"/></graphics>
 <name><value>DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.end">
 <graphics><position x="14127.0" y="3030.0"/></graphics>
 <name><value>DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="DistributeBall2Teammates.KickBall.running">
 <graphics><position x="14811.0" y="830.0"/></graphics>
 <name><value>DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.GKStop">
 <graphics><position x="11367.0" y="4680.0"/></graphics>
 <name><value>task.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.begin">
 <graphics><position x="13947.0" y="4680.0"/></graphics>
 <name><value>GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.end">
 <graphics><position x="13947.0" y="5230.0"/></graphics>
 <name><value>GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStop.StopGK.running">
 <graphics><position x="11407.0" y="4900.0"/></graphics>
 <name><value>GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="6428.0" y="280.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="4842.0" y="2700.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="6548.0" y="2700.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="5389.0" y="2700.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="6668.0" y="1380.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="6028.0" y="1380.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="4968.0" y="1380.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="5201.0" y="2700.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="234.0" y="280.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInGoal">
 <graphics><position x="3768.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal">
 <graphics><position x="4096.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToPenaltyArea.from_GKInOffGoal">
 <graphics><position x="1902.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToPenaltyArea.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInGoal">
 <graphics><position x="1588.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea">
 <graphics><position x="4459.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKFollowsBallToCloseGoal.from_GKInOffGoal">
 <graphics><position x="2251.0" y="2700.0"/></graphics>
 <name><value>GKFollowsBallToCloseGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLeavesPosition">
 <graphics><position x="2268.0" y="2150.0"/></graphics>
 <name><value>GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallMovesAwayFromGK">
 <graphics><position x="6704.0" y="2700.0"/></graphics>
 <name><value>BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStartsMoving">
 <graphics><position x="88.0" y="280.0"/></graphics>
 <name><value>GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GameEnds">
 <graphics><position x="3228.0" y="280.0"/></graphics>
 <name><value>GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKLosesSightOfBall">
 <graphics><position x="6308.0" y="2700.0"/></graphics>
 <name><value>GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKSeesBallAgain">
 <graphics><position x="5048.0" y="2700.0"/></graphics>
 <name><value>GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="8532.0" y="2480.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="10996.0" y="2480.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="8173.0" y="2810.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="7992.0" y="2810.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="7732.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="8152.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="7092.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="10752.0" y="2480.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="7192.0" y="1930.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="8312.0" y="1710.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="StopGK.GKStopped">
 <graphics><position x="7592.0" y="5010.0"/></graphics>
 <name><value>StopGK.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.NOT_GKHasBall">
 <graphics><position x="14707.0" y="280.0"/></graphics>
 <name><value>GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKDefend">
 <graphics><position x="14607.0" y="500.0"/></graphics>
 <name><value>GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.GKSeeBall">
 <graphics><position x="14527.0" y="720.0"/></graphics>
 <name><value>GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.call.BallInterception">
 <graphics><position x="14567.0" y="940.0"/></graphics>
 <name><value>GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInPenaltyArea">
 <graphics><position x="14874.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T0">
 <graphics><position x="15245.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.call.LeaveGoal">
 <graphics><position x="14487.0" y="1710.0"/></graphics>
 <name><value>BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="15334.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="15067.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="14787.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.when.GKClose2Ball">
 <graphics><position x="13987.0" y="1930.0"/></graphics>
 <name><value>LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T1">
 <graphics><position x="14687.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.KickBall">
 <graphics><position x="15069.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.KickBall">
 <graphics><position x="15231.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.KickOrCatch.T2">
 <graphics><position x="13987.0" y="2260.0"/></graphics>
 <name><value>LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.start.CatchBall">
 <graphics><position x="14265.0" y="2480.0"/></graphics>
 <name><value>LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall">
 <graphics><position x="14167.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.stop.CatchBall_2">
 <graphics><position x="15001.0" y="2810.0"/></graphics>
 <name><value>LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.exit">
 <graphics><position x="14387.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.loop.again">
 <graphics><position x="15447.0" y="3140.0"/></graphics>
 <name><value>LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="LeaveGoal.finish">
 <graphics><position x="14407.0" y="3360.0"/></graphics>
 <name><value>LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.T1">
 <graphics><position x="15530.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine">
 <graphics><position x="15087.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="16687.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.LeaveOrStay.Back">
 <graphics><position x="14956.0" y="1490.0"/></graphics>
 <name><value>BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition">
 <graphics><position x="13867.0" y="1710.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition">
 <graphics><position x="15027.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="15387.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="15627.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInCloseGoal">
 <graphics><position x="14567.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.GoTowardsTheBall">
 <graphics><position x="14287.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="12767.0" y="1710.0"/></graphics>
 <name><value>BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.CatchBall">
 <graphics><position x="13207.0" y="1930.0"/></graphics>
 <name><value>BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall">
 <graphics><position x="13527.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.CatchBall_2">
 <graphics><position x="14383.0" y="2810.0"/></graphics>
 <name><value>BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.when.BallInOffGoal">
 <graphics><position x="15205.0" y="1160.0"/></graphics>
 <name><value>BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.Go2HomePosition_2">
 <graphics><position x="14618.0" y="1490.0"/></graphics>
 <name><value>BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="14287.0" y="1930.0"/></graphics>
 <name><value>BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="14307.0" y="2260.0"/></graphics>
 <name><value>BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="13927.0" y="2480.0"/></graphics>
 <name><value>BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.exit">
 <graphics><position x="14367.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.loop.again">
 <graphics><position x="15127.0" y="3580.0"/></graphics>
 <name><value>BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallInterception.finish">
 <graphics><position x="14367.0" y="3800.0"/></graphics>
 <name><value>BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="15057.0" y="720.0"/></graphics>
 <name><value>GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.start.Go2HomePosition">
 <graphics><position x="13487.0" y="940.0"/></graphics>
 <name><value>GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.stop.Go2HomePosition">
 <graphics><position x="13479.0" y="1930.0"/></graphics>
 <name><value>GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKDefend.finish">
 <graphics><position x="14127.0" y="4020.0"/></graphics>
 <name><value>GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.when.GKHasBall">
 <graphics><position x="11927.0" y="280.0"/></graphics>
 <name><value>GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.DistributeBall2Teammates">
 <graphics><position x="14795.0" y="500.0"/></graphics>
 <name><value>GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.start.KickBall">
 <graphics><position x="14736.0" y="720.0"/></graphics>
 <name><value>DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="14687.0" y="2810.0"/></graphics>
 <name><value>DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DistributeBall2Teammates.finish">
 <graphics><position x="14107.0" y="3140.0"/></graphics>
 <name><value>DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.exit">
 <graphics><position x="14047.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.loop.again">
 <graphics><position x="14427.0" y="4240.0"/></graphics>
 <name><value>GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.call.GKStop">
 <graphics><position x="13907.0" y="4570.0"/></graphics>
 <name><value>GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.start.StopGK">
 <graphics><position x="13947.0" y="4790.0"/></graphics>
 <name><value>GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.stop.StopGK">
 <graphics><position x="13947.0" y="5010.0"/></graphics>
 <name><value>GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKStop.finish">
 <graphics><position x="13907.0" y="5340.0"/></graphics>
 <name><value>GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GKTask.finish">
 <graphics><position x="11327.0" y="5560.0"/></graphics>
 <name><value>GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5943.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5937.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6105.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6105.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6105.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6105.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6105.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6105.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6105.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6105.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6105.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6105.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6105.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6105.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="6105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="6105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="6105.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="6105.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="6105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="6105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="6105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="6105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="6241.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="6241.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="6105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="6105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="6105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="6105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="6105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="6105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="6105.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="6105.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="6105.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="6105.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="6425.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="6425.0" y="712.0" curvePoint="false"/>
 <arcpath id="036" x="6425.0" y="656.0" curvePoint="false"/>
 <arcpath id="037" x="6425.0" y="602.0" curvePoint="false"/>
 <arcpath id="038" x="6425.0" y="546.0" curvePoint="false"/>
 <arcpath id="039" x="6425.0" y="492.0" curvePoint="false"/>
 <arcpath id="040" x="6425.0" y="436.0" curvePoint="false"/>
 <arcpath id="041" x="6425.0" y="382.0" curvePoint="false"/>
 <arcpath id="042" x="6443.0" y="326.0" curvePoint="false"/>
 <arcpath id="043" x="6443.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3423.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3420.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6440.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6443.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6443.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="6443.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="6425.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="6425.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="6425.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="6425.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="6425.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="6425.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="6425.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="6425.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="6105.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="6105.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="6105.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="6105.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="6105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="6105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="6105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="6105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="6105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="6105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="6241.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="6241.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="6105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="6105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="6105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="6105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="6105.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="6105.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="6105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="6105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="6105.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="6105.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="6105.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="6105.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="6105.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="6105.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="6105.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="6105.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="6105.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="6105.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="6105.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="6105.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="5937.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="5943.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6443.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="6446.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3582.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3576.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentAttacks" source="NOT_GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2844.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4445.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4445.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4857.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4857.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4430.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4427.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4854.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4857.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5623.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5626.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="5445.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="5445.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="5785.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="5785.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="5785.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="5785.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="5785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="5785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="5785.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="5785.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="5785.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="5785.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="5785.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="5785.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="5785.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="5785.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="5785.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="5785.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="5785.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="5785.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="5785.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="5785.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="5065.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="5065.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="4860.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="4857.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_GKHasBall" source="OpponentAttacks" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4857.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4857.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4445.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4445.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2844.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4857.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4848.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4265.4" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4857.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4866.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="5145.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="5145.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="5905.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="5905.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="5905.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="5905.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="5905.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="5905.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="5905.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="5905.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="5905.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="5905.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="5905.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="5905.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="5905.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="5905.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="5905.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="5905.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="5905.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="5905.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="5905.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="5905.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="5525.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="5525.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="5768.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="5762.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4275.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6554.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6563.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6068.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6071.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6560.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6563.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentShoots" source="NOT_GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2852.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="6545.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="6545.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="6563.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="6563.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3576.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3588.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6785.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6785.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="6785.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="6785.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="6785.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="6785.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="6785.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="6785.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="6785.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="6785.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="6785.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="6785.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="6785.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="6785.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="6785.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="6785.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="6785.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="6785.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="6785.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="6785.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="6811.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="6811.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="6585.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="6585.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="6585.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="6585.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="6585.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="6585.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="6585.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="6585.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="6585.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="6585.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="6585.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="6585.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="6585.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="6585.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="6585.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="6585.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="6585.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="6585.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="6585.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="6585.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="6585.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="6585.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="6572.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="6563.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6563.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6554.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4275.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6563.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6560.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6071.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6068.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_GKHasBall" source="OpponentShoots" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6563.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6563.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6545.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6545.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2852.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6563.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6566.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6545.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6545.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="6545.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="6545.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="6545.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="6545.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="6545.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="6545.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="6545.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="6545.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="6545.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="6545.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="6545.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="6545.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="6545.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="6545.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="6545.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="6545.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="6545.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="6545.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="6545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="6545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="6565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="6565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="6565.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="6565.0" y="1262.0" curvePoint="false"/>
 <arcpath id="028" x="6565.0" y="1206.0" curvePoint="false"/>
 <arcpath id="029" x="6565.0" y="1152.0" curvePoint="false"/>
 <arcpath id="030" x="6565.0" y="1096.0" curvePoint="false"/>
 <arcpath id="031" x="6565.0" y="1042.0" curvePoint="false"/>
 <arcpath id="032" x="6565.0" y="986.0" curvePoint="false"/>
 <arcpath id="033" x="6565.0" y="932.0" curvePoint="false"/>
 <arcpath id="034" x="6565.0" y="876.0" curvePoint="false"/>
 <arcpath id="035" x="6565.0" y="822.0" curvePoint="false"/>
 <arcpath id="036" x="6565.0" y="766.0" curvePoint="false"/>
 <arcpath id="037" x="6565.0" y="712.0" curvePoint="false"/>
 <arcpath id="038" x="6565.0" y="656.0" curvePoint="false"/>
 <arcpath id="039" x="6565.0" y="602.0" curvePoint="false"/>
 <arcpath id="040" x="6565.0" y="546.0" curvePoint="false"/>
 <arcpath id="041" x="6565.0" y="492.0" curvePoint="false"/>
 <arcpath id="042" x="6565.0" y="436.0" curvePoint="false"/>
 <arcpath id="043" x="6565.0" y="382.0" curvePoint="false"/>
 <arcpath id="044" x="6630.0" y="326.0" curvePoint="false"/>
 <arcpath id="045" x="6630.0" y="272.0" curvePoint="false"/>
 <arcpath id="046" x="6630.0" y="224.0" curvePoint="false"/>
 <arcpath id="047" x="3430.2" y="224.0" curvePoint="false"/>
 <arcpath id="048" x="3430.2" y="216.0" curvePoint="false"/>
 <arcpath id="049" x="3423.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3423.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3425.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3425.4" y="220.0" curvePoint="false"/>
 <arcpath id="003" x="6620.0" y="220.0" curvePoint="false"/>
 <arcpath id="004" x="6620.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="6620.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="6465.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="6465.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="6465.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="6465.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="6465.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="6465.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="6465.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="6465.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="6465.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="6465.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="6465.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="6465.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="6465.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="6465.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="6465.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="6465.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="6465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="6465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="6465.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="6465.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="6365.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="6365.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="6365.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="6365.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="6365.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="6365.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="6365.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="6365.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="6365.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="6365.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="6365.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="6365.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="6365.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="6365.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="6365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="6365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="6365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="6365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="6365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="6365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="6365.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="6365.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="5411.2" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="5404.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6068.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6065.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5401.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5404.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallReachesCloseGoal" source="NOT_GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2848.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="5385.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="5385.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="5404.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="5404.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3736.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3736.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="6505.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="6505.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="6405.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="6405.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="6405.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="6405.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="6405.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="6405.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="6405.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="6405.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="6405.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="6405.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="6405.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="6405.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="6405.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="6405.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="6405.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="6405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="6405.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="6405.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="6405.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="6405.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="6405.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="6405.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="5416.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="5404.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4270.2" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5392.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5404.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5404.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5411.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6365.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6365.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="6365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="6365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="6365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="6365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="6365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="6365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="6365.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="6365.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="6365.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="6365.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="6365.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="6365.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="6365.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="6365.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="6365.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="6365.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="6365.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="6365.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="6365.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="6365.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="6465.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="6465.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="6465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="6465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="028" x="6465.0" y="1206.0" curvePoint="false"/>
 <arcpath id="029" x="6465.0" y="1152.0" curvePoint="false"/>
 <arcpath id="030" x="6465.0" y="1096.0" curvePoint="false"/>
 <arcpath id="031" x="6465.0" y="1042.0" curvePoint="false"/>
 <arcpath id="032" x="6465.0" y="986.0" curvePoint="false"/>
 <arcpath id="033" x="6465.0" y="932.0" curvePoint="false"/>
 <arcpath id="034" x="6465.0" y="876.0" curvePoint="false"/>
 <arcpath id="035" x="6465.0" y="822.0" curvePoint="false"/>
 <arcpath id="036" x="6465.0" y="766.0" curvePoint="false"/>
 <arcpath id="037" x="6465.0" y="712.0" curvePoint="false"/>
 <arcpath id="038" x="6465.0" y="656.0" curvePoint="false"/>
 <arcpath id="039" x="6465.0" y="602.0" curvePoint="false"/>
 <arcpath id="040" x="6465.0" y="546.0" curvePoint="false"/>
 <arcpath id="041" x="6465.0" y="492.0" curvePoint="false"/>
 <arcpath id="042" x="6465.0" y="436.0" curvePoint="false"/>
 <arcpath id="043" x="6465.0" y="382.0" curvePoint="false"/>
 <arcpath id="044" x="6620.0" y="326.0" curvePoint="false"/>
 <arcpath id="045" x="6620.0" y="272.0" curvePoint="false"/>
 <arcpath id="046" x="6620.0" y="220.0" curvePoint="false"/>
 <arcpath id="047" x="3425.4" y="220.0" curvePoint="false"/>
 <arcpath id="048" x="3425.4" y="216.0" curvePoint="false"/>
 <arcpath id="049" x="3423.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5404.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5401.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6065.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6068.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_GKHasBall" source="BallReachesCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5404.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5404.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="5385.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="5385.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2848.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5404.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5406.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6203.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6203.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="6185.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="6185.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="6185.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="6185.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="6185.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="6185.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="6185.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="6185.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="6185.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="6185.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="6185.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="6185.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="6185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="6185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="6185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="6185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="6185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="6185.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="6185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="6185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="6251.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="6251.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="3590.2" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="3583.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5404.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5396.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4433.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4430.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3423.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3435.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6745.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6745.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="6745.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="6745.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="6745.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="6745.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="6745.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="6745.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="6745.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="6745.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="6745.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="6745.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="6745.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="6745.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="6745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="6745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="6745.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="6745.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="6745.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="6745.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="6695.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="6683.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6068.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6062.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6505.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6505.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6505.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6505.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6505.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6505.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6505.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6505.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6505.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6505.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="6505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="6505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="6505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="6505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="6505.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="6505.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="6505.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="6505.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="6680.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="6683.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallEntersGoal" source="NOT_GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2858.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2858.0" y="2868.0" curvePoint="false"/>
 <arcpath id="003" x="6705.0" y="2868.0" curvePoint="false"/>
 <arcpath id="004" x="6705.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="6705.0" y="2802.0" curvePoint="false"/>
 <arcpath id="006" x="6882.0" y="2746.0" curvePoint="false"/>
 <arcpath id="007" x="6882.0" y="2692.0" curvePoint="false"/>
 <arcpath id="008" x="6705.0" y="2636.0" curvePoint="false"/>
 <arcpath id="009" x="6705.0" y="2582.0" curvePoint="false"/>
 <arcpath id="010" x="6705.0" y="2526.0" curvePoint="false"/>
 <arcpath id="011" x="6705.0" y="2472.0" curvePoint="false"/>
 <arcpath id="012" x="6705.0" y="2416.0" curvePoint="false"/>
 <arcpath id="013" x="6705.0" y="2362.0" curvePoint="false"/>
 <arcpath id="014" x="6705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="015" x="6705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="016" x="6705.0" y="2196.0" curvePoint="false"/>
 <arcpath id="017" x="6705.0" y="2142.0" curvePoint="false"/>
 <arcpath id="018" x="6705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="019" x="6705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="020" x="6705.0" y="1976.0" curvePoint="false"/>
 <arcpath id="021" x="6705.0" y="1922.0" curvePoint="false"/>
 <arcpath id="022" x="6705.0" y="1866.0" curvePoint="false"/>
 <arcpath id="023" x="6705.0" y="1812.0" curvePoint="false"/>
 <arcpath id="024" x="6705.0" y="1756.0" curvePoint="false"/>
 <arcpath id="025" x="6705.0" y="1702.0" curvePoint="false"/>
 <arcpath id="026" x="6705.0" y="1646.0" curvePoint="false"/>
 <arcpath id="027" x="6705.0" y="1592.0" curvePoint="false"/>
 <arcpath id="028" x="6705.0" y="1536.0" curvePoint="false"/>
 <arcpath id="029" x="6705.0" y="1482.0" curvePoint="false"/>
 <arcpath id="030" x="6686.0" y="1426.0" curvePoint="false"/>
 <arcpath id="031" x="6683.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6881.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="6881.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6705.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6705.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="6705.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="6705.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="6705.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="6705.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="6705.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="6705.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="6705.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="6705.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="6705.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="6705.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="6705.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="6705.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="6705.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="6705.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="6705.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="6705.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="6705.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="6705.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="6689.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="6683.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3583.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3595.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="6671.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="6683.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6683.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6695.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="6745.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="6745.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="6745.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="6745.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="6745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="6745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="6745.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="6745.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="6745.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="6745.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="6745.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="6745.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="6745.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="6745.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="6745.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="6745.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="6745.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="6745.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="6745.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="6745.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="3435.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="3423.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6683.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6680.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6505.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6505.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="6505.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="6505.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="6505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="6505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="6505.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="6505.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="6505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="6505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="6505.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="6505.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="6505.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="6505.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="6505.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="6505.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="6505.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="6505.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="6505.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="6505.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="6062.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="6068.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_GKHasBall" source="BallEntersGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6683.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6686.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6705.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6705.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="6705.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="6705.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="6705.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="6705.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="6705.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="6705.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="6705.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="6705.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="6705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="6705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="6705.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="6705.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="6705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="6705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="6705.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="6705.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="6705.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="6705.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="6705.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="6705.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="6882.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="6882.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="6705.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="6705.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="6705.0" y="2868.0" curvePoint="false"/>
 <arcpath id="029" x="2858.0" y="2868.0" curvePoint="false"/>
 <arcpath id="030" x="2858.0" y="2912.0" curvePoint="false"/>
 <arcpath id="031" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6683.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6683.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="6665.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="6665.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="6665.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="6665.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="6665.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="6665.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="6665.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="6665.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="6665.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="6665.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="6665.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="6665.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="6665.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="6665.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="6665.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="6665.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="6665.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="6665.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="6665.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="6665.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="6763.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="6763.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6683.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6677.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="3742.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="3736.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3576.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3576.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="6205.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="6205.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="6205.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="6205.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="6205.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="6205.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="6205.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="6205.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="6205.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="6205.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="6025.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="6025.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="6025.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="6025.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="6025.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="6025.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="6025.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="6025.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="6025.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="6025.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="6049.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="6043.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallClearedFromCloseGoal" source="NOT_GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2854.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2854.0" y="2860.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="2860.0" curvePoint="false"/>
 <arcpath id="004" x="6625.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="6625.0" y="2802.0" curvePoint="false"/>
 <arcpath id="006" x="6691.0" y="2746.0" curvePoint="false"/>
 <arcpath id="007" x="6691.0" y="2692.0" curvePoint="false"/>
 <arcpath id="008" x="6625.0" y="2636.0" curvePoint="false"/>
 <arcpath id="009" x="6625.0" y="2582.0" curvePoint="false"/>
 <arcpath id="010" x="6625.0" y="2526.0" curvePoint="false"/>
 <arcpath id="011" x="6625.0" y="2472.0" curvePoint="false"/>
 <arcpath id="012" x="6625.0" y="2416.0" curvePoint="false"/>
 <arcpath id="013" x="6625.0" y="2362.0" curvePoint="false"/>
 <arcpath id="014" x="6625.0" y="2306.0" curvePoint="false"/>
 <arcpath id="015" x="6625.0" y="2252.0" curvePoint="false"/>
 <arcpath id="016" x="6625.0" y="2196.0" curvePoint="false"/>
 <arcpath id="017" x="6625.0" y="2142.0" curvePoint="false"/>
 <arcpath id="018" x="6625.0" y="2086.0" curvePoint="false"/>
 <arcpath id="019" x="6625.0" y="2032.0" curvePoint="false"/>
 <arcpath id="020" x="6625.0" y="1976.0" curvePoint="false"/>
 <arcpath id="021" x="6625.0" y="1922.0" curvePoint="false"/>
 <arcpath id="022" x="6625.0" y="1866.0" curvePoint="false"/>
 <arcpath id="023" x="6625.0" y="1812.0" curvePoint="false"/>
 <arcpath id="024" x="6625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="025" x="6625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="026" x="6625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="027" x="6625.0" y="1592.0" curvePoint="false"/>
 <arcpath id="028" x="6625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="029" x="6625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="030" x="6049.0" y="1426.0" curvePoint="false"/>
 <arcpath id="031" x="6043.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4430.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4427.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6065.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6065.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6065.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6065.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6065.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6065.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6065.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6065.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6065.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6065.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="6065.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="6065.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="6065.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="6065.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="6065.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="6065.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="6065.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="6065.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="6065.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="6065.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="6043.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="6043.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3583.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3585.4" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="6037.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="6043.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6043.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6049.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="6025.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="6025.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="6025.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="6025.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="6025.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="6025.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="6025.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="6025.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="6025.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="6025.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="6205.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="6205.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="6205.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="6205.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="6205.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="6205.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="6205.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="6205.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="6205.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="6205.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="3576.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="3576.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_GKHasBall" source="BallClearedFromCloseGoal" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6043.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6049.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="6625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="6625.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="6625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="6625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="6625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="6625.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="6625.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="6625.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="6625.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="6625.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="6625.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="6625.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="6625.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="6625.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="6625.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="6625.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="6625.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="6625.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="6625.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="6625.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="6625.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="6691.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="6691.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="6625.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="6625.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="6625.0" y="2860.0" curvePoint="false"/>
 <arcpath id="029" x="2854.0" y="2860.0" curvePoint="false"/>
 <arcpath id="030" x="2854.0" y="2912.0" curvePoint="false"/>
 <arcpath id="031" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6043.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6037.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="3585.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="3585.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="3585.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="3585.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="3585.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="3585.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="3305.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="3305.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="4165.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="4165.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="4165.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="4165.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="4165.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="4165.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="4165.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="4165.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="3885.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="3885.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="4005.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="4005.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="4257.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="4263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6043.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="6043.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="3730.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="3736.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3576.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3570.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="5565.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="5565.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="5525.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="5525.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="5525.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="5525.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="5525.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="5525.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="5525.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="5525.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="5365.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="5365.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="5365.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="5365.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="5365.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="5365.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="5365.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="5365.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="5125.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="5125.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="4977.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="4983.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallLeavesPenaltyArea" source="NOT_GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2842.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4305.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4305.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="4829.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="4829.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="5025.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="5025.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="5625.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="5625.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="5625.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="5625.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="5625.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="5625.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="5625.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="5625.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="5625.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="5625.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="5625.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="5625.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="5625.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="5625.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="5625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="5625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="5625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="5625.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="5625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="5625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="4983.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="4983.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5762.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5762.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4989.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="4983.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4263.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4045.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4045.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3925.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3925.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="4205.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="4205.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="4205.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="4205.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="4205.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="4205.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="4205.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="4205.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="3345.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="3345.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="3625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="3625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="3625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="3625.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="3625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="3625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="4977.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="4983.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4983.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4977.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="5125.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="5125.0" y="1262.0" curvePoint="false"/>
 <arcpath id="004" x="5365.0" y="1206.0" curvePoint="false"/>
 <arcpath id="005" x="5365.0" y="1152.0" curvePoint="false"/>
 <arcpath id="006" x="5365.0" y="1096.0" curvePoint="false"/>
 <arcpath id="007" x="5365.0" y="1042.0" curvePoint="false"/>
 <arcpath id="008" x="5365.0" y="986.0" curvePoint="false"/>
 <arcpath id="009" x="5365.0" y="932.0" curvePoint="false"/>
 <arcpath id="010" x="5365.0" y="876.0" curvePoint="false"/>
 <arcpath id="011" x="5365.0" y="822.0" curvePoint="false"/>
 <arcpath id="012" x="5525.0" y="766.0" curvePoint="false"/>
 <arcpath id="013" x="5525.0" y="712.0" curvePoint="false"/>
 <arcpath id="014" x="5525.0" y="656.0" curvePoint="false"/>
 <arcpath id="015" x="5525.0" y="602.0" curvePoint="false"/>
 <arcpath id="016" x="5525.0" y="546.0" curvePoint="false"/>
 <arcpath id="017" x="5525.0" y="492.0" curvePoint="false"/>
 <arcpath id="018" x="5525.0" y="436.0" curvePoint="false"/>
 <arcpath id="019" x="5525.0" y="382.0" curvePoint="false"/>
 <arcpath id="020" x="5565.0" y="326.0" curvePoint="false"/>
 <arcpath id="021" x="5565.0" y="272.0" curvePoint="false"/>
 <arcpath id="022" x="3570.0" y="216.0" curvePoint="false"/>
 <arcpath id="023" x="3576.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_GKHasBall" source="BallLeavesPenaltyArea" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4983.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4983.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5625.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5625.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="5625.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="5625.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="5625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="5625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="5625.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="5625.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="5625.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="5625.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="5625.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="5625.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="5625.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="5625.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="5625.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="5625.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="5625.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="5625.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="5625.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="5625.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="5025.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="5025.0" y="2636.0" curvePoint="false"/>
 <arcpath id="024" x="4829.0" y="2692.0" curvePoint="false"/>
 <arcpath id="025" x="4829.0" y="2746.0" curvePoint="false"/>
 <arcpath id="026" x="4305.0" y="2802.0" curvePoint="false"/>
 <arcpath id="027" x="4305.0" y="2856.0" curvePoint="false"/>
 <arcpath id="028" x="2842.0" y="2912.0" curvePoint="false"/>
 <arcpath id="029" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4983.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4983.0" y="1372.0" curvePoint="false"/>
 <arcpath id="002" x="5620.0" y="1316.0" curvePoint="false"/>
 <arcpath id="003" x="5623.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4983.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4989.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="004" x="5945.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="5945.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="5945.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="5945.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="5945.0" y="1812.0" curvePoint="false"/>
 <arcpath id="009" x="5945.0" y="1866.0" curvePoint="false"/>
 <arcpath id="010" x="5945.0" y="1922.0" curvePoint="false"/>
 <arcpath id="011" x="5945.0" y="1976.0" curvePoint="false"/>
 <arcpath id="012" x="5945.0" y="2032.0" curvePoint="false"/>
 <arcpath id="013" x="5945.0" y="2086.0" curvePoint="false"/>
 <arcpath id="014" x="5945.0" y="2142.0" curvePoint="false"/>
 <arcpath id="015" x="5945.0" y="2196.0" curvePoint="false"/>
 <arcpath id="016" x="5945.0" y="2252.0" curvePoint="false"/>
 <arcpath id="017" x="5945.0" y="2306.0" curvePoint="false"/>
 <arcpath id="018" x="5945.0" y="2362.0" curvePoint="false"/>
 <arcpath id="019" x="5945.0" y="2416.0" curvePoint="false"/>
 <arcpath id="020" x="5945.0" y="2472.0" curvePoint="false"/>
 <arcpath id="021" x="5945.0" y="2526.0" curvePoint="false"/>
 <arcpath id="022" x="4421.0" y="2582.0" curvePoint="false"/>
 <arcpath id="023" x="4430.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to OpponentRecoversBall" source="NOT_GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2846.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="5085.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="5085.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="5216.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="5216.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5943.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="5943.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5213.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5216.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_GKHasBall" source="OpponentRecoversBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5216.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5216.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="5085.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="5085.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2846.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5216.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5219.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6059.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6068.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to CaughtBallStops" source="GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2743.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2731.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1965.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="1965.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="2583.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="2583.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="1305.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="1305.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="1305.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="1305.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="1305.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="1305.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="1305.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="1305.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="1305.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="1305.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="1305.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="1305.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="745.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="745.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="745.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="745.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="745.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="745.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="745.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="745.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="745.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="745.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="745.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="745.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="745.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="745.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="745.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="745.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="385.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="385.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="385.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="385.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="385.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="385.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="385.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="385.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="245.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="245.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="245.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="245.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="249.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="249.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3423.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3415.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="246.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="249.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to GKHasBall" source="CaughtBallStops" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="249.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="249.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="245.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="245.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="245.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="245.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="385.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="385.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="385.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="385.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="385.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="385.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="385.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="385.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="745.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="745.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="745.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="745.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="745.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="745.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="745.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="745.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="745.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="745.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="745.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="745.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="745.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="745.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="745.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="745.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="745.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="745.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="1305.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="1305.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="1305.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="1305.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="1305.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="1305.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="1305.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="1305.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="1305.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="1305.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="1305.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="1305.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="2583.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="2583.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="1965.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="1965.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="2731.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="2743.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="249.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="252.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3564.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3576.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3484.714285714286" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3780.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3783.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4255.8" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3795.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3783.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3928.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3925.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3790.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3783.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToPenaltyArea.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToPenaltyArea.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2606.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3771.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3783.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3783.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3780.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3484.714285714286" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3783.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3795.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4255.8" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3783.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3785.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3772.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3775.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToPenaltyArea.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3783.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="3775.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2710.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2707.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3488.1428571428573" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4108.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4111.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4260.6" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4123.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4111.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3928.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3931.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4118.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4111.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to GKFollowsBallToPenaltyArea.from_GKInCloseGoal" source="GKInCloseGoal" target="GKFollowsBallToPenaltyArea.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2839.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2842.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4099.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4111.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4111.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4108.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3488.1428571428573" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4111.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4123.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4260.6" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4111.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4113.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3778.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3775.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInCloseGoal to NOT_GKInCloseGoal" source="GKFollowsBallToPenaltyArea.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4111.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4103.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2981.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2978.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3474.4285714285716" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1914.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1917.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="BallInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4251.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1929.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1917.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPenaltyArea to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="NOT_GKInPenaltyArea" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3928.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3919.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1924.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1917.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToPenaltyArea.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToPenaltyArea.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="320.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1905.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1917.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1917.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1914.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3474.4285714285716" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to BallInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1917.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1929.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4251.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to GKInPenaltyArea" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1917.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1919.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3766.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3775.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToPenaltyArea.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToPenaltyArea.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1917.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1909.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="445.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="448.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3471.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1615.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1603.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3583.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3571.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="245.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="245.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="245.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="245.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="245.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="245.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="245.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="245.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="245.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="245.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="245.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="245.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="245.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="245.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="245.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="245.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="245.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="245.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="245.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="1591.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="1603.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2978.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2969.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1610.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1603.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInGoal to GKFollowsBallToCloseGoal.from_GKInGoal" source="GKInGoal" target="GKFollowsBallToCloseGoal.from_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2603.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2600.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1595.8" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1603.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1615.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3471.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1591.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="245.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="245.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="245.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="245.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="245.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="245.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="245.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="245.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="245.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="245.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="245.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="245.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="245.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="245.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="245.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="245.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="245.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="245.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="245.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="3571.0" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="3583.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1605.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2830.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2839.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInGoal to NOT_GKInGoal" source="GKFollowsBallToCloseGoal.from_GKInGoal" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1603.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1600.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2704.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2707.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3491.5714285714284" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4471.6" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4474.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3583.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3580.6" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="4165.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="4165.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="4165.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="4165.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="4165.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="4165.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="4165.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="4165.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="3465.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="3465.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="4665.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="4665.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="4665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="4665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="4665.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="4665.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="4665.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="4665.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="4665.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="4665.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="4665.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="4665.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="4857.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="4857.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="4486.0" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="4474.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2978.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2987.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4466.8" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4474.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to GKFollowsBallToCloseGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="GKFollowsBallToCloseGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3775.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3784.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="4476.4" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="4474.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4474.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4471.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3491.5714285714284" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4474.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4486.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4857.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4857.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="4665.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="4665.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="4665.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="4665.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="4665.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="4665.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="4665.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="4665.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="4665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="4665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="4665.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="4665.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="3465.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="3465.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="4165.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="4165.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="4165.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="4165.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="4165.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="4165.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="4165.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="4165.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="3580.6" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="3583.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4474.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4462.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2848.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2839.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="GKFollowsBallToCloseGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4474.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="4481.2" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3937.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3928.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKClose2Ball" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3477.8571428571427" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2278.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2266.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="BallInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3583.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3575.8" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="385.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="385.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="385.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="385.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="385.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="385.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="385.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="385.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="385.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="385.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="385.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="385.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="385.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="385.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="385.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="385.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="385.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="385.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="385.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="385.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="385.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="385.0" y="2526.0" curvePoint="false"/>
 <arcpath id="024" x="583.0" y="2582.0" curvePoint="false"/>
 <arcpath id="025" x="583.0" y="2636.0" curvePoint="false"/>
 <arcpath id="026" x="2263.6" y="2692.0" curvePoint="false"/>
 <arcpath id="027" x="2266.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInCloseGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="NOT_GKInCloseGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2978.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2975.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2273.2" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2266.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to GKFollowsBallToCloseGoal.from_GKInOffGoal" source="GKInOffGoal" target="GKFollowsBallToCloseGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="326.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2254.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2266.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKClose2Ball" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2266.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2278.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3477.8571428571427" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to BallInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2266.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2263.6" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="583.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="583.0" y="2582.0" curvePoint="false"/>
 <arcpath id="004" x="385.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="385.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="385.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="385.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="385.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="385.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="385.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="385.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="385.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="385.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="385.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="385.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="385.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="385.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="385.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="385.0" y="1702.0" curvePoint="false"/>
 <arcpath id="020" x="385.0" y="1646.0" curvePoint="false"/>
 <arcpath id="021" x="385.0" y="1592.0" curvePoint="false"/>
 <arcpath id="022" x="385.0" y="1536.0" curvePoint="false"/>
 <arcpath id="023" x="385.0" y="1482.0" curvePoint="false"/>
 <arcpath id="024" x="385.0" y="1426.0" curvePoint="false"/>
 <arcpath id="025" x="385.0" y="1372.0" curvePoint="false"/>
 <arcpath id="026" x="3575.8" y="1316.0" curvePoint="false"/>
 <arcpath id="027" x="3583.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to GKInCloseGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2266.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2268.4" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="2836.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="2839.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKFollowsBallToCloseGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="GKFollowsBallToCloseGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2266.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2258.8" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="451.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="448.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to GKLeavesPosition" source="NOT_GKInGoal" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2707.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2698.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="2605.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="2605.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="2605.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="2605.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="2265.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="2265.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="2283.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="2283.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKLeavesPosition" source="GKInPosition" target="GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2977.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="2280.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="2283.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInGoal" source="GKLeavesPosition" target="NOT_GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2283.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2283.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2265.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2265.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="2605.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="2605.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="2605.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="2605.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="2698.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="2707.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKLeavesPosition to NOT_GKInPosition" source="GKLeavesPosition" target="NOT_GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2283.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2286.0" y="2142.0" curvePoint="false"/>
 <arcpath id="002" x="3115.0" y="2086.0" curvePoint="false"/>
 <arcpath id="003" x="3115.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallMovesAwayFromGK" source="NOT_GKHasBall" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2856.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2856.0" y="2864.0" curvePoint="false"/>
 <arcpath id="003" x="6665.0" y="2864.0" curvePoint="false"/>
 <arcpath id="004" x="6665.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="6665.0" y="2802.0" curvePoint="false"/>
 <arcpath id="006" x="6719.0" y="2746.0" curvePoint="false"/>
 <arcpath id="007" x="6719.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallMovesAwayFromGK" source="NOT_BallStopped" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6068.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6077.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6725.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6719.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallMovesAwayFromGK" source="GKClose2Ball" target="BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3495.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6713.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6719.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKHasBall" source="BallMovesAwayFromGK" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6719.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6719.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6665.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6665.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="6665.0" y="2864.0" curvePoint="false"/>
 <arcpath id="005" x="2856.0" y="2864.0" curvePoint="false"/>
 <arcpath id="006" x="2856.0" y="2912.0" curvePoint="false"/>
 <arcpath id="007" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_BallStopped" source="BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6719.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6725.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="6077.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="6068.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMovesAwayFromGK to NOT_GKClose2Ball" source="BallMovesAwayFromGK" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6719.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6719.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="3624.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="3615.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to GKStartsMoving" source="BallMoving2Goal" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3423.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3411.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="103.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="103.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStartsMoving" source="GKStopped" target="GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="2637.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="2625.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="2625.0" y="5002.0" curvePoint="false"/>
 <arcpath id="004" x="2665.0" y="4946.0" curvePoint="false"/>
 <arcpath id="005" x="2665.0" y="4892.0" curvePoint="false"/>
 <arcpath id="006" x="2665.0" y="4836.0" curvePoint="false"/>
 <arcpath id="007" x="2665.0" y="4782.0" curvePoint="false"/>
 <arcpath id="008" x="2665.0" y="4726.0" curvePoint="false"/>
 <arcpath id="009" x="2665.0" y="4672.0" curvePoint="false"/>
 <arcpath id="010" x="2665.0" y="4616.0" curvePoint="false"/>
 <arcpath id="011" x="2665.0" y="4562.0" curvePoint="false"/>
 <arcpath id="012" x="2665.0" y="4506.0" curvePoint="false"/>
 <arcpath id="013" x="2665.0" y="4452.0" curvePoint="false"/>
 <arcpath id="014" x="2665.0" y="4396.0" curvePoint="false"/>
 <arcpath id="015" x="2665.0" y="4342.0" curvePoint="false"/>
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
 <arcpath id="088" x="100.0" y="326.0" curvePoint="false"/>
 <arcpath id="089" x="103.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to BallMoving2Goal" source="GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="103.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="103.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3411.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3423.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKStartsMoving to NOT_GKStopped" source="GKStartsMoving" target="NOT_GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="103.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="106.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="105.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="105.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="105.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="105.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="105.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="105.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="105.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="105.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="105.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="105.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="105.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="105.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="105.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="105.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="105.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="105.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="105.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="105.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="105.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="105.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="105.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="105.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="105.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="105.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="105.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="105.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="105.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="105.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="105.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="105.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="105.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="105.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="105.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="105.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="105.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="105.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="105.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="105.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="105.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="105.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="105.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="105.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="105.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="105.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="105.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="105.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="105.0" y="2966.0" curvePoint="false"/>
 <arcpath id="050" x="105.0" y="3022.0" curvePoint="false"/>
 <arcpath id="051" x="105.0" y="3076.0" curvePoint="false"/>
 <arcpath id="052" x="105.0" y="3132.0" curvePoint="false"/>
 <arcpath id="053" x="105.0" y="3186.0" curvePoint="false"/>
 <arcpath id="054" x="105.0" y="3242.0" curvePoint="false"/>
 <arcpath id="055" x="105.0" y="3296.0" curvePoint="false"/>
 <arcpath id="056" x="105.0" y="3352.0" curvePoint="false"/>
 <arcpath id="057" x="105.0" y="3406.0" curvePoint="false"/>
 <arcpath id="058" x="105.0" y="3462.0" curvePoint="false"/>
 <arcpath id="059" x="105.0" y="3516.0" curvePoint="false"/>
 <arcpath id="060" x="105.0" y="3572.0" curvePoint="false"/>
 <arcpath id="061" x="105.0" y="3626.0" curvePoint="false"/>
 <arcpath id="062" x="105.0" y="3682.0" curvePoint="false"/>
 <arcpath id="063" x="105.0" y="3736.0" curvePoint="false"/>
 <arcpath id="064" x="105.0" y="3792.0" curvePoint="false"/>
 <arcpath id="065" x="105.0" y="3846.0" curvePoint="false"/>
 <arcpath id="066" x="105.0" y="3902.0" curvePoint="false"/>
 <arcpath id="067" x="105.0" y="3956.0" curvePoint="false"/>
 <arcpath id="068" x="105.0" y="4012.0" curvePoint="false"/>
 <arcpath id="069" x="105.0" y="4066.0" curvePoint="false"/>
 <arcpath id="070" x="105.0" y="4122.0" curvePoint="false"/>
 <arcpath id="071" x="105.0" y="4176.0" curvePoint="false"/>
 <arcpath id="072" x="105.0" y="4232.0" curvePoint="false"/>
 <arcpath id="073" x="105.0" y="4286.0" curvePoint="false"/>
 <arcpath id="074" x="2725.0" y="4342.0" curvePoint="false"/>
 <arcpath id="075" x="2725.0" y="4396.0" curvePoint="false"/>
 <arcpath id="076" x="2725.0" y="4452.0" curvePoint="false"/>
 <arcpath id="077" x="2725.0" y="4506.0" curvePoint="false"/>
 <arcpath id="078" x="2725.0" y="4562.0" curvePoint="false"/>
 <arcpath id="079" x="2725.0" y="4616.0" curvePoint="false"/>
 <arcpath id="080" x="2725.0" y="4672.0" curvePoint="false"/>
 <arcpath id="081" x="2725.0" y="4726.0" curvePoint="false"/>
 <arcpath id="082" x="2725.0" y="4782.0" curvePoint="false"/>
 <arcpath id="083" x="2725.0" y="4836.0" curvePoint="false"/>
 <arcpath id="084" x="2725.0" y="4892.0" curvePoint="false"/>
 <arcpath id="085" x="2725.0" y="4946.0" curvePoint="false"/>
 <arcpath id="086" x="2725.0" y="5002.0" curvePoint="false"/>
 <arcpath id="087" x="2725.0" y="5056.0" curvePoint="false"/>
 <arcpath id="088" x="2751.0" y="5112.0" curvePoint="false"/>
 <arcpath id="089" x="2754.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GameStart to GameEnds" source="GameStart" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3183.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3183.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3243.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3243.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GameEnds" source="NOT_GameOver" target="GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3147.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="3144.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="2805.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="2805.0" y="4232.0" curvePoint="false"/>
 <arcpath id="004" x="205.0" y="4176.0" curvePoint="false"/>
 <arcpath id="005" x="205.0" y="4122.0" curvePoint="false"/>
 <arcpath id="006" x="205.0" y="4066.0" curvePoint="false"/>
 <arcpath id="007" x="205.0" y="4012.0" curvePoint="false"/>
 <arcpath id="008" x="205.0" y="3956.0" curvePoint="false"/>
 <arcpath id="009" x="205.0" y="3902.0" curvePoint="false"/>
 <arcpath id="010" x="205.0" y="3846.0" curvePoint="false"/>
 <arcpath id="011" x="205.0" y="3792.0" curvePoint="false"/>
 <arcpath id="012" x="205.0" y="3736.0" curvePoint="false"/>
 <arcpath id="013" x="205.0" y="3682.0" curvePoint="false"/>
 <arcpath id="014" x="205.0" y="3626.0" curvePoint="false"/>
 <arcpath id="015" x="205.0" y="3572.0" curvePoint="false"/>
 <arcpath id="016" x="205.0" y="3516.0" curvePoint="false"/>
 <arcpath id="017" x="205.0" y="3462.0" curvePoint="false"/>
 <arcpath id="018" x="205.0" y="3406.0" curvePoint="false"/>
 <arcpath id="019" x="205.0" y="3352.0" curvePoint="false"/>
 <arcpath id="020" x="205.0" y="3296.0" curvePoint="false"/>
 <arcpath id="021" x="205.0" y="3242.0" curvePoint="false"/>
 <arcpath id="022" x="205.0" y="3186.0" curvePoint="false"/>
 <arcpath id="023" x="205.0" y="3132.0" curvePoint="false"/>
 <arcpath id="024" x="205.0" y="3076.0" curvePoint="false"/>
 <arcpath id="025" x="205.0" y="3022.0" curvePoint="false"/>
 <arcpath id="026" x="205.0" y="2966.0" curvePoint="false"/>
 <arcpath id="027" x="205.0" y="2912.0" curvePoint="false"/>
 <arcpath id="028" x="205.0" y="2856.0" curvePoint="false"/>
 <arcpath id="029" x="205.0" y="2802.0" curvePoint="false"/>
 <arcpath id="030" x="205.0" y="2746.0" curvePoint="false"/>
 <arcpath id="031" x="205.0" y="2692.0" curvePoint="false"/>
 <arcpath id="032" x="205.0" y="2636.0" curvePoint="false"/>
 <arcpath id="033" x="205.0" y="2582.0" curvePoint="false"/>
 <arcpath id="034" x="205.0" y="2526.0" curvePoint="false"/>
 <arcpath id="035" x="205.0" y="2472.0" curvePoint="false"/>
 <arcpath id="036" x="205.0" y="2416.0" curvePoint="false"/>
 <arcpath id="037" x="205.0" y="2362.0" curvePoint="false"/>
 <arcpath id="038" x="205.0" y="2306.0" curvePoint="false"/>
 <arcpath id="039" x="205.0" y="2252.0" curvePoint="false"/>
 <arcpath id="040" x="205.0" y="2196.0" curvePoint="false"/>
 <arcpath id="041" x="205.0" y="2142.0" curvePoint="false"/>
 <arcpath id="042" x="205.0" y="2086.0" curvePoint="false"/>
 <arcpath id="043" x="205.0" y="2032.0" curvePoint="false"/>
 <arcpath id="044" x="205.0" y="1976.0" curvePoint="false"/>
 <arcpath id="045" x="205.0" y="1922.0" curvePoint="false"/>
 <arcpath id="046" x="205.0" y="1866.0" curvePoint="false"/>
 <arcpath id="047" x="205.0" y="1812.0" curvePoint="false"/>
 <arcpath id="048" x="205.0" y="1756.0" curvePoint="false"/>
 <arcpath id="049" x="205.0" y="1702.0" curvePoint="false"/>
 <arcpath id="050" x="205.0" y="1646.0" curvePoint="false"/>
 <arcpath id="051" x="205.0" y="1592.0" curvePoint="false"/>
 <arcpath id="052" x="205.0" y="1536.0" curvePoint="false"/>
 <arcpath id="053" x="205.0" y="1482.0" curvePoint="false"/>
 <arcpath id="054" x="205.0" y="1426.0" curvePoint="false"/>
 <arcpath id="055" x="205.0" y="1372.0" curvePoint="false"/>
 <arcpath id="056" x="205.0" y="1316.0" curvePoint="false"/>
 <arcpath id="057" x="205.0" y="1262.0" curvePoint="false"/>
 <arcpath id="058" x="205.0" y="1206.0" curvePoint="false"/>
 <arcpath id="059" x="205.0" y="1152.0" curvePoint="false"/>
 <arcpath id="060" x="205.0" y="1096.0" curvePoint="false"/>
 <arcpath id="061" x="205.0" y="1042.0" curvePoint="false"/>
 <arcpath id="062" x="205.0" y="986.0" curvePoint="false"/>
 <arcpath id="063" x="205.0" y="932.0" curvePoint="false"/>
 <arcpath id="064" x="205.0" y="876.0" curvePoint="false"/>
 <arcpath id="065" x="205.0" y="822.0" curvePoint="false"/>
 <arcpath id="066" x="205.0" y="766.0" curvePoint="false"/>
 <arcpath id="067" x="205.0" y="712.0" curvePoint="false"/>
 <arcpath id="068" x="205.0" y="656.0" curvePoint="false"/>
 <arcpath id="069" x="205.0" y="602.0" curvePoint="false"/>
 <arcpath id="070" x="205.0" y="546.0" curvePoint="false"/>
 <arcpath id="071" x="205.0" y="492.0" curvePoint="false"/>
 <arcpath id="072" x="205.0" y="436.0" curvePoint="false"/>
 <arcpath id="073" x="205.0" y="382.0" curvePoint="false"/>
 <arcpath id="074" x="3240.0" y="326.0" curvePoint="false"/>
 <arcpath id="075" x="3243.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameStart" source="GameEnds" target="GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3243.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3183.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3183.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GameEnds to GameOver" source="GameEnds" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3243.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3246.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="5465.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="5465.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="5465.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="5465.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="5465.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="5465.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="5465.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="5465.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="5305.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="5305.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="5305.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="5305.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="5305.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="5305.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="5165.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="5165.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="5045.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="5045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="4805.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="4805.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="5085.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="5085.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="5085.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="5085.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="5085.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="5085.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="4765.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="4765.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="4765.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="4765.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="4765.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="4765.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="4765.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="4765.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="4765.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="4765.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="4765.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="4765.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="4765.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="4765.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="4905.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="4905.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="4819.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="4819.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="4185.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="4185.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="3665.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="3665.0" y="2966.0" curvePoint="false"/>
 <arcpath id="050" x="3665.0" y="3022.0" curvePoint="false"/>
 <arcpath id="051" x="3665.0" y="3076.0" curvePoint="false"/>
 <arcpath id="052" x="3485.0" y="3132.0" curvePoint="false"/>
 <arcpath id="053" x="3485.0" y="3186.0" curvePoint="false"/>
 <arcpath id="054" x="3485.0" y="3242.0" curvePoint="false"/>
 <arcpath id="055" x="3485.0" y="3296.0" curvePoint="false"/>
 <arcpath id="056" x="3485.0" y="3352.0" curvePoint="false"/>
 <arcpath id="057" x="3485.0" y="3406.0" curvePoint="false"/>
 <arcpath id="058" x="3485.0" y="3462.0" curvePoint="false"/>
 <arcpath id="059" x="3485.0" y="3516.0" curvePoint="false"/>
 <arcpath id="060" x="3245.0" y="3572.0" curvePoint="false"/>
 <arcpath id="061" x="3245.0" y="3626.0" curvePoint="false"/>
 <arcpath id="062" x="3245.0" y="3682.0" curvePoint="false"/>
 <arcpath id="063" x="3245.0" y="3736.0" curvePoint="false"/>
 <arcpath id="064" x="3245.0" y="3792.0" curvePoint="false"/>
 <arcpath id="065" x="3245.0" y="3846.0" curvePoint="false"/>
 <arcpath id="066" x="3245.0" y="3902.0" curvePoint="false"/>
 <arcpath id="067" x="3245.0" y="3956.0" curvePoint="false"/>
 <arcpath id="068" x="3245.0" y="4012.0" curvePoint="false"/>
 <arcpath id="069" x="3245.0" y="4066.0" curvePoint="false"/>
 <arcpath id="070" x="3245.0" y="4122.0" curvePoint="false"/>
 <arcpath id="071" x="3245.0" y="4176.0" curvePoint="false"/>
 <arcpath id="072" x="3245.0" y="4232.0" curvePoint="false"/>
 <arcpath id="073" x="3245.0" y="4286.0" curvePoint="false"/>
 <arcpath id="074" x="3040.0" y="4342.0" curvePoint="false"/>
 <arcpath id="075" x="3043.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKLosesSightOfBall" source="NOT_GKHasBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2850.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="6305.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="6305.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="6323.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="6323.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKLosesSightOfBall" source="GKSeeBall" target="GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4634.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6320.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKHasBall" source="GKLosesSightOfBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6323.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6305.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6305.0" y="2856.0" curvePoint="false"/>
 <arcpath id="004" x="2850.0" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKLosesSightOfBall to NOT_GKSeeBall" source="GKLosesSightOfBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="6326.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4739.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4736.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKSeesBallAgain" source="NOT_GKSeeBall" target="GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4736.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4733.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="5066.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="5063.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="GKSeesBallAgain to GKSeeBall" source="GKSeesBallAgain" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5063.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="5060.0" y="2692.0" curvePoint="false"/>
 <arcpath id="002" x="4628.0" y="2636.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15372.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15366.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="8547.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="8547.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4623.285714285715" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="8553.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="8547.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3615.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3609.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="8547.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="8547.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8547.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8547.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15366.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15372.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8547.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8553.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4623.285714285715" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8547.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8541.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="8541.0" y="2534.0" curvePoint="false"/>
 <arcpath id="003" x="3477.0" y="2534.0" curvePoint="false"/>
 <arcpath id="004" x="3477.0" y="2582.0" curvePoint="false"/>
 <arcpath id="005" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15372.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15372.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="11011.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="11011.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4633.571428571428" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="11005.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="11011.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6068.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6074.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="11017.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="11011.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11011.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11011.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15372.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15372.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11011.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11005.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4633.571428571428" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11011.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="11011.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5949.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5943.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14822.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="14816.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="8191.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="8188.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4622.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3325.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3325.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="8185.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="8188.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2743.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2740.6" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="8185.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="8188.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8188.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8191.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="14816.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="14822.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8188.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8185.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="3325.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="3325.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="4622.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8188.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8191.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="2862.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13882.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="13870.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="8013.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="8007.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4616.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3165.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3165.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="3165.0" y="2754.0" curvePoint="false"/>
 <arcpath id="005" x="8007.0" y="2754.0" curvePoint="false"/>
 <arcpath id="006" x="8007.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="8007.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3481.285714285714" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3085.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3085.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="3085.0" y="2750.0" curvePoint="false"/>
 <arcpath id="005" x="8001.0" y="2750.0" curvePoint="false"/>
 <arcpath id="006" x="8001.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="8007.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2860.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="8010.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="8007.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8013.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="13870.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="13882.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8007.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="8007.0" y="2754.0" curvePoint="false"/>
 <arcpath id="003" x="3165.0" y="2754.0" curvePoint="false"/>
 <arcpath id="004" x="3165.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="3165.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="4616.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8001.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="8001.0" y="2750.0" curvePoint="false"/>
 <arcpath id="003" x="3085.0" y="2750.0" curvePoint="false"/>
 <arcpath id="004" x="3085.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="3085.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="3481.285714285714" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8007.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8004.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="2735.8" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="2743.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15143.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15135.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="7750.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="7747.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4616.428571428572" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7759.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7747.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2983.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="2545.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="2545.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="2645.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="2645.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="2805.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="2805.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="7744.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="7747.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2707.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2710.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7741.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7747.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2839.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2839.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7747.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7747.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7747.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7750.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15135.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15143.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7747.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7759.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4616.428571428572" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7747.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7744.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="2805.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="2805.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="2645.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="2645.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="2545.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="2545.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="2983.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7747.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7735.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2603.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7747.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7753.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2978.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2978.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15143.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15139.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="8170.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="8167.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4619.857142857143" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="8179.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="8167.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2989.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="3245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="3245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="3145.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="3145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="2925.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="2925.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="8164.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="8167.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2707.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2716.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="8161.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="8167.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3775.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3775.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="8167.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="8167.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8167.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8170.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15139.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15143.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8167.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8179.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4619.857142857143" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8167.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8164.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="2925.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="2925.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="3145.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="3145.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="3245.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="3245.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="2989.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8167.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8155.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2609.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8167.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="8173.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3928.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3928.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15143.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15131.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="7110.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="7107.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4613.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7119.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7107.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2971.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="2165.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="2165.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="2165.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="2165.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="2165.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="2165.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="7104.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="7107.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2707.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="2704.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7113.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7107.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="323.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="7095.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="7107.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7107.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7110.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15131.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15143.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7107.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7119.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4613.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7107.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7104.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="2165.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="2165.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="2165.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="2165.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="2165.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="2165.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="2971.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7107.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7107.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2597.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2603.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7107.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7101.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="448.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="448.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15143.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15143.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="10770.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="10767.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4630.142857142857" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10761.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10767.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2995.0" y="2086.0" curvePoint="false"/>
 <arcpath id="002" x="5825.0" y="2142.0" curvePoint="false"/>
 <arcpath id="003" x="5825.0" y="2196.0" curvePoint="false"/>
 <arcpath id="004" x="5825.0" y="2252.0" curvePoint="false"/>
 <arcpath id="005" x="5825.0" y="2306.0" curvePoint="false"/>
 <arcpath id="006" x="5825.0" y="2362.0" curvePoint="false"/>
 <arcpath id="007" x="5825.0" y="2416.0" curvePoint="false"/>
 <arcpath id="008" x="10764.0" y="2472.0" curvePoint="false"/>
 <arcpath id="009" x="10767.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6068.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6068.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="10773.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="10767.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10767.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10770.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="15143.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="15143.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10767.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10761.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4630.142857142857" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10767.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10764.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="5825.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="5825.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="5825.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="5825.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="5825.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="5825.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="2995.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10767.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="10767.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5943.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5943.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13662.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13653.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="7207.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="7207.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3115.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3115.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="7210.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="7207.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7207.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7207.0" y="1922.0" curvePoint="false"/>
 <arcpath id="002" x="13653.0" y="1866.0" curvePoint="false"/>
 <arcpath id="003" x="13662.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7207.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7204.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2974.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14402.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14399.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="8327.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="8327.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4626.714285714285" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="9549.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="9549.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="9549.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="9549.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="9549.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="9549.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="9549.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="9549.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="9549.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="9549.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="9549.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="9549.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="8349.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="8349.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="8333.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="8327.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3615.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3615.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="8809.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="8809.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="8689.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="8689.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="8489.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="8489.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="8489.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="8489.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="8489.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="8489.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="8709.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="8709.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="8129.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="8129.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="8327.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="8327.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8327.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="8327.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="14399.0" y="1646.0" curvePoint="false"/>
 <arcpath id="003" x="14402.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8327.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="8333.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="8349.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="8349.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="9549.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="9549.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="9549.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="9549.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="9549.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="9549.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="9549.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="9549.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="9549.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="9549.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="9549.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="9549.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="4626.714285714285" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8327.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="8321.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="7549.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="7549.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="8129.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="8129.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="8309.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="8309.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="8309.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="8309.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="8109.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="8109.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="7889.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="7889.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="8519.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="8519.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="8519.0" y="2530.0" curvePoint="false"/>
 <arcpath id="017" x="3471.0" y="2530.0" curvePoint="false"/>
 <arcpath id="018" x="3471.0" y="2582.0" curvePoint="false"/>
 <arcpath id="019" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to StopGK.GKStopped" source="action.StopGK" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14022.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="14019.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="7607.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="7607.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKStopped to StopGK.GKStopped" source="NOT_GKStopped" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2754.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="2757.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="7610.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="7607.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to action.StopGK" source="StopGK.GKStopped" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7607.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="7607.0" y="5002.0" curvePoint="false"/>
 <arcpath id="002" x="14019.0" y="4946.0" curvePoint="false"/>
 <arcpath id="003" x="14022.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to GKStopped" source="StopGK.GKStopped" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7607.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="7604.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="2643.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="2643.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.NOT_GKHasBall" source="GKTask.begin" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14622.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="14622.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="14664.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="14664.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="14722.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="14722.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to GKTask.when.NOT_GKHasBall" source="NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2866.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="15644.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="15644.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="15644.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="15644.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="16364.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="16364.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="16998.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="16998.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="16964.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="16964.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="16964.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="16964.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="16964.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="16964.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="16964.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="16964.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="16964.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="16964.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="17019.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="17019.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="16964.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="16964.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="16964.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="16964.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="16964.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="16964.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="16784.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="16784.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="16944.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="16944.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="17244.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="17244.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="17244.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="17244.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="17244.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="17244.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="17244.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="17244.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="17404.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="17404.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="17404.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="17404.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="17404.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="17404.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="17404.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="17404.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="14725.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="14722.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to GKTask.when.NOT_GKHasBall.held" source="GKTask.when.NOT_GKHasBall" target="GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14722.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="14719.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="14622.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="14622.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall to NOT_GKHasBall" source="GKTask.when.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14722.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="14725.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="17404.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="17404.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="17404.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="17404.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="17404.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="17404.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="17404.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="17404.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="17244.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="17244.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="17244.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="17244.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="17244.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="17244.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="17244.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="17244.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="16944.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="16944.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="16784.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="16784.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="16964.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="16964.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="16964.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="16964.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="16964.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="16964.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="17019.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="17019.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="16964.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="16964.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="16964.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="16964.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="16964.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="16964.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="16964.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="16964.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="16964.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="16964.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="16998.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="16998.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="16364.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="16364.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="15644.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="15644.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="15644.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="15644.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="2866.0" y="2912.0" curvePoint="false"/>
 <arcpath id="049" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.NOT_GKHasBall.held to GKTask.call.GKDefend" source="GKTask.when.NOT_GKHasBall.held" target="GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14622.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="14622.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="14622.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="14622.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to task.GKDefend" source="GKTask.call.GKDefend" target="task.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14622.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="14619.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11742.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11742.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKDefend to GKDefend.begin" source="GKTask.call.GKDefend" target="GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14622.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="14625.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="14800.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="14800.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.GKSeeBall" source="GKDefend.begin" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14800.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="14797.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="14542.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="14542.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GKDefend.when.GKSeeBall" source="GKSeeBall" target="GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4625.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4637.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="15952.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="15952.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="15973.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="15973.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="15764.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="15764.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="15764.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="15764.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="15764.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="15764.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="15764.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="15764.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="14764.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="14764.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="15044.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="15044.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="15251.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="15251.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="15517.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="15517.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="15350.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="15350.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="14644.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="14644.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="15192.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="15192.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="14604.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="14604.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="14842.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="14842.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="15153.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="15153.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="14545.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="14542.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKDefend.when.GKSeeBall.held" source="GKDefend.when.GKSeeBall" target="GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14542.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="14539.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="14582.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="14582.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall to GKSeeBall" source="GKDefend.when.GKSeeBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14542.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="14545.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="15153.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="15153.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="14842.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="14842.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="14604.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="14604.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="15192.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="15192.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="14644.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="14644.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="15350.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="15350.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="15517.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="15517.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="15251.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="15251.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="15044.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="15044.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="14764.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="14764.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="15764.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="15764.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="15764.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="15764.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="15764.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="15764.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="15764.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="15764.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="15973.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="15973.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="15952.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="15952.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="4637.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="4625.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.GKSeeBall.held to GKDefend.call.BallInterception" source="GKDefend.when.GKSeeBall.held" target="GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14582.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="14582.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="14582.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="14582.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to task.BallInterception" source="GKDefend.call.BallInterception" target="task.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14582.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="14579.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="12062.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="12062.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.call.BallInterception to BallInterception.begin" source="GKDefend.call.BallInterception" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14582.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="14585.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="14802.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="14802.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInPenaltyArea" source="BallInterception.begin" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14802.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="14799.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="14889.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="14889.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4269.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="15344.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="15344.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="15344.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="15344.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="15353.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="15353.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="15374.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="15374.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="15244.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="15244.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="15596.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="15596.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="14644.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="14644.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="14924.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="14924.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="15241.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="15241.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="15507.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="15507.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="14984.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="14984.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="14424.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="14424.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="14886.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="14889.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInterception.when.BallInPenaltyArea.held" source="BallInterception.when.BallInPenaltyArea" target="BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14889.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14892.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="14524.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="14524.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="15012.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="15012.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14889.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14886.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="14424.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="14424.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="14984.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="14984.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="15507.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="15507.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="15241.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="15241.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="14924.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="14924.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="14644.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="14644.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="15596.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="15596.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="15244.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="15244.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="15374.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="15374.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="15353.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="15353.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="15344.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="15344.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="15344.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="15344.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="4269.0" y="2582.0" curvePoint="false"/>
 <arcpath id="027" x="4263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T0" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15012.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15012.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="15260.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="15260.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0 to BallInterception.LeaveOrStay.T0.taken" source="BallInterception.LeaveOrStay.T0" target="BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15260.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="15260.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14952.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="14952.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T0.taken to BallInterception.call.LeaveGoal" source="BallInterception.LeaveOrStay.T0.taken" target="BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14952.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14952.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="14502.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="14502.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to task.LeaveGoal" source="BallInterception.call.LeaveGoal" target="task.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14502.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="14499.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="12742.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="12742.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.call.LeaveGoal to LeaveGoal.begin" source="BallInterception.call.LeaveGoal" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14502.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="14505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="15302.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="15302.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.NOT_GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15302.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="15302.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15349.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15349.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball" source="NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3615.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3621.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="15304.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="15304.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="15334.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="15334.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="15343.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="15343.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="15364.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="15364.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="15204.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="15204.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="15352.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="15349.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to LeaveGoal.when.NOT_GKClose2Ball.held" source="LeaveGoal.when.NOT_GKClose2Ball" target="LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15349.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15346.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="15064.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="15064.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="15082.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="15082.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball to NOT_GKClose2Ball" source="LeaveGoal.when.NOT_GKClose2Ball" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15349.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15352.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="15204.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="15204.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="15364.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="15364.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="15343.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="15343.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="15334.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="15334.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="15304.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="15304.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="3621.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="3615.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.NOT_GKClose2Ball.held to LeaveGoal.start.CloseTheShotAngle" source="LeaveGoal.when.NOT_GKClose2Ball.held" target="LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15082.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="15082.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="15082.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="15082.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to action.CloseTheShotAngle" source="LeaveGoal.start.CloseTheShotAngle" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15082.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15085.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15372.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15372.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CloseTheShotAngle to LeaveGoal.CloseTheShotAngle.running" source="LeaveGoal.start.CloseTheShotAngle" target="LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15082.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15079.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14582.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14582.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to LeaveGoal.stop.CloseTheShotAngle" source="action.CloseTheShotAngle" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15372.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15378.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14805.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14802.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CloseTheShotAngle.running to LeaveGoal.stop.CloseTheShotAngle" source="LeaveGoal.CloseTheShotAngle.running" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14582.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14582.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14799.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14802.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.stop.CloseTheShotAngle" source="GKClose2Ball" target="LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3495.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="14799.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="14802.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to LeaveGoal.loop" source="LeaveGoal.stop.CloseTheShotAngle" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14802.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14805.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15164.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15164.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15294.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15294.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="15437.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="15437.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="14724.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="14724.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="14691.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="14682.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CloseTheShotAngle to GKClose2Ball" source="LeaveGoal.stop.CloseTheShotAngle" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14802.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14799.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="3495.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.begin to LeaveGoal.when.GKClose2Ball" source="LeaveGoal.begin" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15302.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="15296.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="14002.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="14002.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to LeaveGoal.when.GKClose2Ball" source="GKClose2Ball" target="LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3489.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3489.0" y="2542.0" curvePoint="false"/>
 <arcpath id="003" x="14495.0" y="2542.0" curvePoint="false"/>
 <arcpath id="004" x="14495.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="14495.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="14531.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="14531.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="14639.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="14639.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="14532.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="14532.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="14084.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="14084.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="13999.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="14002.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to LeaveGoal.when.GKClose2Ball.held" source="LeaveGoal.when.GKClose2Ball" target="LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14002.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14005.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="14124.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="14124.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="14560.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="14560.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball to GKClose2Ball" source="LeaveGoal.when.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14002.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13999.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="14084.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="14084.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="14532.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="14532.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="14639.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="14639.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="14531.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="14531.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="14495.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="14495.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="14495.0" y="2542.0" curvePoint="false"/>
 <arcpath id="013" x="3489.0" y="2542.0" curvePoint="false"/>
 <arcpath id="014" x="3489.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T1" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14560.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="14563.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="14702.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="14702.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1 to LeaveGoal.KickOrCatch.T1.taken" source="LeaveGoal.KickOrCatch.T1" target="LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14702.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="14702.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14885.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14885.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T1.taken to LeaveGoal.start.KickBall" source="LeaveGoal.KickOrCatch.T1.taken" target="LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14885.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14885.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="15084.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="15084.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to action.KickBall" source="LeaveGoal.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15084.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15081.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15004.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15004.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="14819.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="14822.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.KickBall to LeaveGoal.KickBall.running" source="LeaveGoal.start.KickBall" target="LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15084.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15087.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="15084.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="15084.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15082.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15082.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to LeaveGoal.stop.KickBall" source="action.KickBall" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14822.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="14828.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15246.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15246.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickBall.running to LeaveGoal.stop.KickBall" source="LeaveGoal.KickBall.running" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15082.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="15082.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15252.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15246.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.KickBall" source="NOT_GKClose2Ball" target="LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3615.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3618.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3645.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3645.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="15240.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="15246.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to LeaveGoal.loop" source="LeaveGoal.stop.KickBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15246.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15246.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="14684.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="14684.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="14685.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="14682.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.KickBall to NOT_GKClose2Ball" source="LeaveGoal.stop.KickBall" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15246.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15240.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="3645.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="3645.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="3618.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="3615.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.when.GKClose2Ball.held to LeaveGoal.KickOrCatch.T2" source="LeaveGoal.when.GKClose2Ball.held" target="LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14560.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="14557.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="14002.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="14002.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2 to LeaveGoal.KickOrCatch.T2.taken" source="LeaveGoal.KickOrCatch.T2" target="LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14002.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="14002.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="14281.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="14281.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.KickOrCatch.T2.taken to LeaveGoal.start.CatchBall" source="LeaveGoal.KickOrCatch.T2.taken" target="LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14281.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="14281.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="14280.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="14280.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to action.CatchBall" source="LeaveGoal.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14280.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14277.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14004.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="14004.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="13879.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="13882.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.start.CatchBall to LeaveGoal.CatchBall.running" source="LeaveGoal.start.CatchBall" target="LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14280.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="14283.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14784.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="14784.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="14442.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="14442.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall" source="action.CatchBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13882.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="13882.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="14179.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="14182.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14442.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="14439.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="14185.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="14182.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.stop.CatchBall" source="GKHasBall" target="LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2743.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2755.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="14179.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="14182.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14182.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14185.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="14584.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="14584.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="14673.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="14682.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall to GKHasBall" source="LeaveGoal.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14182.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14179.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="2755.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="2743.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to LeaveGoal.stop.CatchBall_2" source="action.CatchBall" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13882.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="13894.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15016.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15016.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.CatchBall.running to LeaveGoal.stop.CatchBall_2" source="LeaveGoal.CatchBall.running" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14442.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="14445.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="15022.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="15016.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to LeaveGoal.stop.CatchBall_2" source="NOT_GKClose2Ball" target="LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3615.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3612.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="3605.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="3605.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="15010.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="15016.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to LeaveGoal.loop" source="LeaveGoal.stop.CatchBall_2" target="LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15016.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15016.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="14624.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="14624.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="14679.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="14682.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.stop.CatchBall_2 to NOT_GKClose2Ball" source="LeaveGoal.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15016.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="15010.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="3605.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="3605.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="3612.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="3615.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.exit" source="LeaveGoal.loop" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14682.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="14679.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="14405.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="14402.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to LeaveGoal.loop.exit" source="GKHasBall" target="LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2743.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2746.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="2805.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="2805.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="14399.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="14402.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to LeaveGoal.end" source="LeaveGoal.loop.exit" target="LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14402.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="14402.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="14402.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="14402.0" y="3265.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.exit to GKHasBall" source="LeaveGoal.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14402.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="14399.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="2805.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="2805.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="2746.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="2743.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop to LeaveGoal.loop.again" source="LeaveGoal.loop" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14682.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="14685.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="15462.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="15462.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to LeaveGoal.loop.again" source="NOT_GKHasBall" target="LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2857.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="4265.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="4265.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="15456.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="15462.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to LeaveGoal.begin" source="LeaveGoal.loop.again" target="LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15462.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="15468.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="17534.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="17534.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="17534.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="17534.0" y="2912.0" curvePoint="false"/>
 <arcpath id="006" x="17534.0" y="2856.0" curvePoint="false"/>
 <arcpath id="007" x="17534.0" y="2802.0" curvePoint="false"/>
 <arcpath id="008" x="17534.0" y="2746.0" curvePoint="false"/>
 <arcpath id="009" x="17534.0" y="2692.0" curvePoint="false"/>
 <arcpath id="010" x="17534.0" y="2636.0" curvePoint="false"/>
 <arcpath id="011" x="17534.0" y="2582.0" curvePoint="false"/>
 <arcpath id="012" x="17534.0" y="2526.0" curvePoint="false"/>
 <arcpath id="013" x="17534.0" y="2472.0" curvePoint="false"/>
 <arcpath id="014" x="17534.0" y="2416.0" curvePoint="false"/>
 <arcpath id="015" x="17534.0" y="2362.0" curvePoint="false"/>
 <arcpath id="016" x="17534.0" y="2306.0" curvePoint="false"/>
 <arcpath id="017" x="17534.0" y="2252.0" curvePoint="false"/>
 <arcpath id="018" x="17534.0" y="2196.0" curvePoint="false"/>
 <arcpath id="019" x="17534.0" y="2142.0" curvePoint="false"/>
 <arcpath id="020" x="17534.0" y="2086.0" curvePoint="false"/>
 <arcpath id="021" x="17534.0" y="2032.0" curvePoint="false"/>
 <arcpath id="022" x="17534.0" y="1976.0" curvePoint="false"/>
 <arcpath id="023" x="17534.0" y="1922.0" curvePoint="false"/>
 <arcpath id="024" x="15308.0" y="1866.0" curvePoint="false"/>
 <arcpath id="025" x="15302.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.loop.again to NOT_GKHasBall" source="LeaveGoal.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15462.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="15456.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="4265.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="4265.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="2857.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.end to LeaveGoal.finish" source="LeaveGoal.end" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14402.0" y="3265.0" curvePoint="false"/>
 <arcpath id="001" x="14402.0" y="3296.0" curvePoint="false"/>
 <arcpath id="002" x="14419.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="14422.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="task.LeaveGoal to LeaveGoal.finish" source="task.LeaveGoal" target="LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12742.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="12742.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="12724.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="12724.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="12904.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="12904.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="13150.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="13150.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="12904.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="12904.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="12904.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="12904.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="12904.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="12904.0" y="2526.0" curvePoint="false"/>
 <arcpath id="014" x="12904.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="12904.0" y="2636.0" curvePoint="false"/>
 <arcpath id="016" x="13564.0" y="2692.0" curvePoint="false"/>
 <arcpath id="017" x="13564.0" y="2746.0" curvePoint="false"/>
 <arcpath id="018" x="13789.0" y="2802.0" curvePoint="false"/>
 <arcpath id="019" x="13789.0" y="2856.0" curvePoint="false"/>
 <arcpath id="020" x="14284.0" y="2912.0" curvePoint="false"/>
 <arcpath id="021" x="14284.0" y="2966.0" curvePoint="false"/>
 <arcpath id="022" x="14368.0" y="3022.0" curvePoint="false"/>
 <arcpath id="023" x="14368.0" y="3076.0" curvePoint="false"/>
 <arcpath id="024" x="14565.0" y="3132.0" curvePoint="false"/>
 <arcpath id="025" x="14565.0" y="3186.0" curvePoint="false"/>
 <arcpath id="026" x="14523.0" y="3242.0" curvePoint="false"/>
 <arcpath id="027" x="14523.0" y="3296.0" curvePoint="false"/>
 <arcpath id="028" x="14425.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="14422.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="LeaveGoal.finish to BallInterception.loop" source="LeaveGoal.finish" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14422.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="14422.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="14510.0" y="3462.0" curvePoint="false"/>
 <arcpath id="003" x="14522.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.T1" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15012.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15018.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="15545.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="15545.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1 to BallInterception.LeaveOrStay.T1.taken" source="BallInterception.LeaveOrStay.T1" target="BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15545.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="15545.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="15279.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="15279.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.T1.taken to BallInterception.start.DefendOnGoalLine" source="BallInterception.LeaveOrStay.T1.taken" target="BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15279.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="15279.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="15102.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="15102.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15102.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15099.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="14164.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="14164.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="14704.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="14704.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="14904.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="14904.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="14904.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="14904.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="14904.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="14904.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="15143.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="15143.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine to BallInterception.DefendOnGoalLine.running" source="BallInterception.start.DefendOnGoalLine" target="BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15102.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="15105.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="16702.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="16702.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15143.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15155.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="16699.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="16702.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running to BallInterception.stop.DefendOnGoalLine" source="BallInterception.DefendOnGoalLine.running" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16702.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="16702.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="16684.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="16684.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="16684.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="16684.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="16684.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="16684.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="16684.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="16684.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="16684.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="16684.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="16705.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="16702.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4430.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4439.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="16699.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="16702.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16702.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16705.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="16084.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="16084.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="15364.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="15364.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="15447.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="15447.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="14864.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="14864.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="14864.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="14864.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="14684.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="14684.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="14684.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="14684.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="14684.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="14684.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="14534.0" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="14522.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16702.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="16699.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4439.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4430.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInPenaltyArea.held to BallInterception.LeaveOrStay.Back" source="BallInterception.when.BallInPenaltyArea.held" target="BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15012.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="15006.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="14971.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="14971.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back to BallInterception.LeaveOrStay.Back.taken" source="BallInterception.LeaveOrStay.Back" target="BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14971.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14971.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14621.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="14621.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.LeaveOrStay.Back.taken to BallInterception.start.Go2HomePosition" source="BallInterception.LeaveOrStay.Back.taken" target="BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14621.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14621.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="13882.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="13882.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13882.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="13879.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="13668.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="13662.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition to BallInterception.Go2HomePosition.running" source="BallInterception.start.Go2HomePosition" target="BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13882.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="13885.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="14302.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="14302.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13662.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13671.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15039.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15042.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running to BallInterception.stop.Go2HomePosition" source="BallInterception.Go2HomePosition.running" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14302.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="14302.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="15045.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="15042.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition" source="GKInPosition" target="BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2992.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="15039.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="15042.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to BallInterception.after.Go2HomePosition" source="BallInterception.stop.Go2HomePosition" target="BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15042.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15045.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="15384.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="15384.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="15402.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="15402.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition to GKInPosition" source="BallInterception.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15042.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="15039.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2992.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition to BallInterception.start.DefendOnGoalLine_2" source="BallInterception.after.Go2HomePosition" target="BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15402.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="15402.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="15402.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="15402.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_2" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15402.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15399.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15149.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15143.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_2 to BallInterception.DefendOnGoalLine.running_2" source="BallInterception.start.DefendOnGoalLine_2" target="BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15402.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="15405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15642.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15642.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_2" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15143.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15151.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="15639.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="15642.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_2 to BallInterception.stop.DefendOnGoalLine_2" source="BallInterception.DefendOnGoalLine.running_2" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15642.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15642.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="15645.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="15642.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4430.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4433.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="15639.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="15642.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15642.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15645.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="14744.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="14744.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="14244.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="14244.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="14669.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="14669.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="14444.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="14444.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="14444.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="14444.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="14644.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="14644.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="14644.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="14644.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="14644.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="14644.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="14529.2" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="14522.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15642.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="15639.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="4433.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="4430.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInCloseGoal" source="BallInterception.begin" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14802.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="14793.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="14582.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="14582.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3583.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="3583.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="14579.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="14582.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInterception.when.BallInCloseGoal.held" source="BallInterception.when.BallInCloseGoal" target="BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14582.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14585.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="14064.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="14064.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="14302.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="14302.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14582.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="14579.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="3583.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="3583.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInCloseGoal.held to BallInterception.start.GoTowardsTheBall" source="BallInterception.when.BallInCloseGoal.held" target="BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14302.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="14302.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="14302.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="14302.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to action.GoTowardsTheBall" source="BallInterception.start.GoTowardsTheBall" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14302.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14305.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14402.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="14402.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.GoTowardsTheBall to BallInterception.GoTowardsTheBall.running" source="BallInterception.start.GoTowardsTheBall" target="BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14302.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14299.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="12682.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="12682.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to BallInterception.stop.GoTowardsTheBall" source="action.GoTowardsTheBall" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14402.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="14405.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="12785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="12782.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.GoTowardsTheBall.running to BallInterception.stop.GoTowardsTheBall" source="BallInterception.GoTowardsTheBall.running" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12682.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="12682.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="12779.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="12782.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to BallInterception.stop.GoTowardsTheBall" source="GKClose2Ball" target="BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3483.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3483.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3483.0" y="2538.0" curvePoint="false"/>
 <arcpath id="003" x="14485.0" y="2538.0" curvePoint="false"/>
 <arcpath id="004" x="14485.0" y="2526.0" curvePoint="false"/>
 <arcpath id="005" x="14485.0" y="2472.0" curvePoint="false"/>
 <arcpath id="006" x="14521.0" y="2416.0" curvePoint="false"/>
 <arcpath id="007" x="14521.0" y="2362.0" curvePoint="false"/>
 <arcpath id="008" x="14200.0" y="2306.0" curvePoint="false"/>
 <arcpath id="009" x="14200.0" y="2252.0" curvePoint="false"/>
 <arcpath id="010" x="13964.0" y="2196.0" curvePoint="false"/>
 <arcpath id="011" x="13964.0" y="2142.0" curvePoint="false"/>
 <arcpath id="012" x="13724.0" y="2086.0" curvePoint="false"/>
 <arcpath id="013" x="13724.0" y="2032.0" curvePoint="false"/>
 <arcpath id="014" x="13727.0" y="1976.0" curvePoint="false"/>
 <arcpath id="015" x="13727.0" y="1922.0" curvePoint="false"/>
 <arcpath id="016" x="13535.0" y="1866.0" curvePoint="false"/>
 <arcpath id="017" x="13535.0" y="1812.0" curvePoint="false"/>
 <arcpath id="018" x="12785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="019" x="12782.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to BallInterception.after.GoTowardsTheBall" source="BallInterception.stop.GoTowardsTheBall" target="BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12782.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="12779.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="13222.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="13222.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.GoTowardsTheBall to GKClose2Ball" source="BallInterception.stop.GoTowardsTheBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12782.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="12785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="13535.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="13535.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="13727.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="13727.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="13724.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="13724.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="13964.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="13964.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="14200.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="14200.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="14521.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="14521.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="14485.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="14485.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="14485.0" y="2538.0" curvePoint="false"/>
 <arcpath id="017" x="3483.0" y="2538.0" curvePoint="false"/>
 <arcpath id="018" x="3483.0" y="2582.0" curvePoint="false"/>
 <arcpath id="019" x="3483.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.GoTowardsTheBall to BallInterception.start.CatchBall" source="BallInterception.after.GoTowardsTheBall" target="BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13222.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13222.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="13222.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="13222.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to action.CatchBall" source="BallInterception.start.CatchBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13222.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13225.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="13684.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="13684.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="13684.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="13684.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="13684.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="13684.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="14253.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="14253.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="14252.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="14252.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="14064.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="14064.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="13885.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="13882.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.CatchBall to BallInterception.CatchBall.running" source="BallInterception.start.CatchBall" target="BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13222.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13219.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="12864.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="12864.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="12882.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="12882.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall" source="action.CatchBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13882.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="13876.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="13545.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="13542.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12882.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="12879.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="12864.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="12864.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="12864.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="12864.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="12864.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="12864.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="12864.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="12864.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="13524.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="13524.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="13539.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="13542.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.stop.CatchBall" source="GKHasBall" target="BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2743.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2750.2" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2750.2" y="2876.0" curvePoint="false"/>
 <arcpath id="003" x="13539.0" y="2876.0" curvePoint="false"/>
 <arcpath id="004" x="13539.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="13542.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to BallInterception.loop" source="BallInterception.stop.CatchBall" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13542.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="13545.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="14364.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="14364.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="14388.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="14388.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="14585.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="14585.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="14564.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="14564.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="14574.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="14574.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="14519.6" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="14522.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall to GKHasBall" source="BallInterception.stop.CatchBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13542.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="13539.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="13539.0" y="2876.0" curvePoint="false"/>
 <arcpath id="003" x="2750.2" y="2876.0" curvePoint="false"/>
 <arcpath id="004" x="2750.2" y="2912.0" curvePoint="false"/>
 <arcpath id="005" x="2743.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to BallInterception.stop.CatchBall_2" source="action.CatchBall" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13882.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="13888.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="14404.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="14398.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.CatchBall.running to BallInterception.stop.CatchBall_2" source="BallInterception.CatchBall.running" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12882.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="12885.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="13084.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="13084.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="13084.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="13084.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="13084.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="13084.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="13084.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="13084.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="13744.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="13744.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="14398.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="14398.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to BallInterception.stop.CatchBall_2" source="NOT_GKClose2Ball" target="BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3615.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="3606.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2593.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2593.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="14392.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="14398.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to BallInterception.loop" source="BallInterception.stop.CatchBall_2" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14398.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14398.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="14324.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="14324.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="14378.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="14378.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="14575.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="14575.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="14533.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="14533.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="14564.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="14564.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="14514.8" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="14522.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.CatchBall_2 to NOT_GKClose2Ball" source="BallInterception.stop.CatchBall_2" target="NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14398.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14392.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="2593.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="2593.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="3606.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="3615.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.begin to BallInterception.when.BallInOffGoal" source="BallInterception.begin" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14802.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="14805.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="15220.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="15220.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5623.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5623.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="15217.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="15220.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInterception.when.BallInOffGoal.held" source="BallInterception.when.BallInOffGoal" target="BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15220.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="15223.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="14164.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="14164.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="14654.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="14654.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal to BallInOffGoal" source="BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15220.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="15217.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="5623.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="5623.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.when.BallInOffGoal.held to BallInterception.start.Go2HomePosition_2" source="BallInterception.when.BallInOffGoal.held" target="BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14654.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="14654.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="14633.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="14633.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to action.Go2HomePosition" source="BallInterception.start.Go2HomePosition_2" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14633.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14630.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="14630.0" y="1544.0" curvePoint="false"/>
 <arcpath id="003" x="13009.0" y="1544.0" curvePoint="false"/>
 <arcpath id="004" x="13009.0" y="1592.0" curvePoint="false"/>
 <arcpath id="005" x="13009.0" y="1646.0" curvePoint="false"/>
 <arcpath id="006" x="13088.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="13088.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="13088.0" y="1760.0" curvePoint="false"/>
 <arcpath id="009" x="13656.0" y="1760.0" curvePoint="false"/>
 <arcpath id="010" x="13656.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="13662.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.Go2HomePosition_2 to BallInterception.Go2HomePosition.running_2" source="BallInterception.start.Go2HomePosition_2" target="BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14633.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="14636.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="13602.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="13602.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to BallInterception.stop.Go2HomePosition_2" source="action.Go2HomePosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13662.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13665.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="14299.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="14302.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.Go2HomePosition.running_2 to BallInterception.stop.Go2HomePosition_2" source="BallInterception.Go2HomePosition.running_2" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13602.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="13602.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="13584.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="13584.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="13964.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="13964.0" y="1866.0" curvePoint="false"/>
 <arcpath id="006" x="14305.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="14302.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to BallInterception.stop.Go2HomePosition_2" source="GKInPosition" target="BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2986.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="14299.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="14302.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to BallInterception.after.Go2HomePosition_2" source="BallInterception.stop.Go2HomePosition_2" target="BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14302.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14305.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="14044.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="14044.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="14222.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="14222.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.Go2HomePosition_2 to GKInPosition" source="BallInterception.stop.Go2HomePosition_2" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14302.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="14299.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2986.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.after.Go2HomePosition_2 to BallInterception.start.DefendOnGoalLine_3" source="BallInterception.after.Go2HomePosition_2" target="BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14222.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="14222.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="14322.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="14322.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to action.DefendOnGoalLine" source="BallInterception.start.DefendOnGoalLine_3" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14322.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="14325.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="15137.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="15143.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.start.DefendOnGoalLine_3 to BallInterception.DefendOnGoalLine.running_3" source="BallInterception.start.DefendOnGoalLine_3" target="BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14322.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="14319.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="13922.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="13922.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to BallInterception.stop.DefendOnGoalLine_3" source="action.DefendOnGoalLine" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15143.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="15147.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="13948.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="13942.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.DefendOnGoalLine.running_3 to BallInterception.stop.DefendOnGoalLine_3" source="BallInterception.DefendOnGoalLine.running_3" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13922.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="13922.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="13942.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="13942.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5762.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="5756.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="1145.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="1145.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="1145.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="1145.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="1145.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="1145.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="1865.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="1865.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="1865.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="1865.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="2225.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="2225.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="2225.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="2225.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="2225.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="2225.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="2565.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="2565.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="13936.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="13942.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to BallInterception.loop" source="BallInterception.stop.DefendOnGoalLine_3" target="BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13942.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="13942.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="13504.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="13504.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="13824.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="13824.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="14659.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="14659.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="14404.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="14404.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="14404.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="14404.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="14604.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="14604.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="14604.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="14604.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="14604.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="14604.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="14524.4" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="14522.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13942.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="13936.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="2565.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="2565.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="2225.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="2225.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="2225.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="2225.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="2225.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="2225.0" y="2032.0" curvePoint="false"/>
 <arcpath id="010" x="1865.0" y="1976.0" curvePoint="false"/>
 <arcpath id="011" x="1865.0" y="1922.0" curvePoint="false"/>
 <arcpath id="012" x="1865.0" y="1866.0" curvePoint="false"/>
 <arcpath id="013" x="1865.0" y="1812.0" curvePoint="false"/>
 <arcpath id="014" x="1145.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="1145.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="1145.0" y="1646.0" curvePoint="false"/>
 <arcpath id="017" x="1145.0" y="1592.0" curvePoint="false"/>
 <arcpath id="018" x="1145.0" y="1536.0" curvePoint="false"/>
 <arcpath id="019" x="1145.0" y="1482.0" curvePoint="false"/>
 <arcpath id="020" x="1145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="021" x="1145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="022" x="5756.0" y="1316.0" curvePoint="false"/>
 <arcpath id="023" x="5762.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.exit" source="BallInterception.loop" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14522.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="14519.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="14385.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="14382.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to BallInterception.loop.exit" source="GKHasBall" target="BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2743.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2740.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="2625.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="2625.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="2625.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="2625.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="2625.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="2625.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="2625.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="2625.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="2625.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="2625.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="14379.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="14382.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to BallInterception.end" source="BallInterception.loop.exit" target="BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14382.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="14382.0" y="3626.0" curvePoint="false"/>
 <arcpath id="002" x="14382.0" y="3682.0" curvePoint="false"/>
 <arcpath id="003" x="14382.0" y="3705.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.exit to GKHasBall" source="BallInterception.loop.exit" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14382.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="14379.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="2625.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="2625.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="2625.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="2625.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="2625.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="2625.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="2625.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="2625.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="2625.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="2625.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="2740.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="2743.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop to BallInterception.loop.again" source="BallInterception.loop" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14522.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="14525.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="15142.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="15142.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to BallInterception.loop.again" source="NOT_GKHasBall" target="BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2851.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="4145.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="4145.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="3965.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="3965.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="3965.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="3965.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="3965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="3965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="3965.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="3965.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="15136.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="15142.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to BallInterception.begin" source="BallInterception.loop.again" target="BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15142.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="15148.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="17544.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="17544.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="17544.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="17544.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="17544.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="17544.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="17544.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="17544.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="17544.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="17544.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="17544.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="17544.0" y="2912.0" curvePoint="false"/>
 <arcpath id="014" x="17544.0" y="2856.0" curvePoint="false"/>
 <arcpath id="015" x="17544.0" y="2802.0" curvePoint="false"/>
 <arcpath id="016" x="17544.0" y="2746.0" curvePoint="false"/>
 <arcpath id="017" x="17544.0" y="2692.0" curvePoint="false"/>
 <arcpath id="018" x="17544.0" y="2636.0" curvePoint="false"/>
 <arcpath id="019" x="17544.0" y="2582.0" curvePoint="false"/>
 <arcpath id="020" x="17544.0" y="2526.0" curvePoint="false"/>
 <arcpath id="021" x="17544.0" y="2472.0" curvePoint="false"/>
 <arcpath id="022" x="17544.0" y="2416.0" curvePoint="false"/>
 <arcpath id="023" x="17544.0" y="2362.0" curvePoint="false"/>
 <arcpath id="024" x="17544.0" y="2306.0" curvePoint="false"/>
 <arcpath id="025" x="17544.0" y="2252.0" curvePoint="false"/>
 <arcpath id="026" x="17544.0" y="2196.0" curvePoint="false"/>
 <arcpath id="027" x="17544.0" y="2142.0" curvePoint="false"/>
 <arcpath id="028" x="17544.0" y="2086.0" curvePoint="false"/>
 <arcpath id="029" x="17544.0" y="2032.0" curvePoint="false"/>
 <arcpath id="030" x="17544.0" y="1976.0" curvePoint="false"/>
 <arcpath id="031" x="17544.0" y="1922.0" curvePoint="false"/>
 <arcpath id="032" x="17544.0" y="1866.0" curvePoint="false"/>
 <arcpath id="033" x="17544.0" y="1812.0" curvePoint="false"/>
 <arcpath id="034" x="17544.0" y="1756.0" curvePoint="false"/>
 <arcpath id="035" x="17544.0" y="1702.0" curvePoint="false"/>
 <arcpath id="036" x="17544.0" y="1646.0" curvePoint="false"/>
 <arcpath id="037" x="17544.0" y="1592.0" curvePoint="false"/>
 <arcpath id="038" x="17544.0" y="1536.0" curvePoint="false"/>
 <arcpath id="039" x="17544.0" y="1482.0" curvePoint="false"/>
 <arcpath id="040" x="17544.0" y="1426.0" curvePoint="false"/>
 <arcpath id="041" x="17544.0" y="1372.0" curvePoint="false"/>
 <arcpath id="042" x="17544.0" y="1316.0" curvePoint="false"/>
 <arcpath id="043" x="17544.0" y="1262.0" curvePoint="false"/>
 <arcpath id="044" x="17544.0" y="1206.0" curvePoint="false"/>
 <arcpath id="045" x="17544.0" y="1152.0" curvePoint="false"/>
 <arcpath id="046" x="14811.0" y="1096.0" curvePoint="false"/>
 <arcpath id="047" x="14802.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.loop.again to NOT_GKHasBall" source="BallInterception.loop.again" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15142.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="15136.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="3965.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="3965.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="3965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="3965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="3965.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="3965.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="3965.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="3965.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="4145.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="4145.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="2851.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.end to BallInterception.finish" source="BallInterception.end" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14382.0" y="3705.0" curvePoint="false"/>
 <arcpath id="001" x="14382.0" y="3736.0" curvePoint="false"/>
 <arcpath id="002" x="14379.0" y="3792.0" curvePoint="false"/>
 <arcpath id="003" x="14382.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="task.BallInterception to BallInterception.finish" source="task.BallInterception" target="BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12062.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="12062.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="12044.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="12044.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="12044.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="12044.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="12044.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="12044.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="12044.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="12044.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="12044.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="12044.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="12044.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="12044.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="12044.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="12044.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="12044.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="12044.0" y="1976.0" curvePoint="false"/>
 <arcpath id="018" x="12584.0" y="2032.0" curvePoint="false"/>
 <arcpath id="019" x="12584.0" y="2086.0" curvePoint="false"/>
 <arcpath id="020" x="12584.0" y="2142.0" curvePoint="false"/>
 <arcpath id="021" x="12584.0" y="2196.0" curvePoint="false"/>
 <arcpath id="022" x="12584.0" y="2252.0" curvePoint="false"/>
 <arcpath id="023" x="12584.0" y="2306.0" curvePoint="false"/>
 <arcpath id="024" x="12584.0" y="2362.0" curvePoint="false"/>
 <arcpath id="025" x="12584.0" y="2416.0" curvePoint="false"/>
 <arcpath id="026" x="12584.0" y="2472.0" curvePoint="false"/>
 <arcpath id="027" x="12584.0" y="2526.0" curvePoint="false"/>
 <arcpath id="028" x="12584.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="12584.0" y="2636.0" curvePoint="false"/>
 <arcpath id="030" x="13244.0" y="2692.0" curvePoint="false"/>
 <arcpath id="031" x="13244.0" y="2746.0" curvePoint="false"/>
 <arcpath id="032" x="13244.0" y="2802.0" curvePoint="false"/>
 <arcpath id="033" x="13244.0" y="2856.0" curvePoint="false"/>
 <arcpath id="034" x="13244.0" y="2912.0" curvePoint="false"/>
 <arcpath id="035" x="13244.0" y="2966.0" curvePoint="false"/>
 <arcpath id="036" x="14044.0" y="3022.0" curvePoint="false"/>
 <arcpath id="037" x="14044.0" y="3076.0" curvePoint="false"/>
 <arcpath id="038" x="14044.0" y="3132.0" curvePoint="false"/>
 <arcpath id="039" x="14044.0" y="3186.0" curvePoint="false"/>
 <arcpath id="040" x="14044.0" y="3242.0" curvePoint="false"/>
 <arcpath id="041" x="14044.0" y="3296.0" curvePoint="false"/>
 <arcpath id="042" x="14044.0" y="3352.0" curvePoint="false"/>
 <arcpath id="043" x="14044.0" y="3406.0" curvePoint="false"/>
 <arcpath id="044" x="14044.0" y="3462.0" curvePoint="false"/>
 <arcpath id="045" x="14044.0" y="3516.0" curvePoint="false"/>
 <arcpath id="046" x="14594.0" y="3572.0" curvePoint="false"/>
 <arcpath id="047" x="14594.0" y="3626.0" curvePoint="false"/>
 <arcpath id="048" x="14552.0" y="3682.0" curvePoint="false"/>
 <arcpath id="049" x="14552.0" y="3736.0" curvePoint="false"/>
 <arcpath id="050" x="14385.0" y="3792.0" curvePoint="false"/>
 <arcpath id="051" x="14382.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="BallInterception.finish to GKDefend.end" source="BallInterception.finish" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14382.0" y="3815.0" curvePoint="false"/>
 <arcpath id="001" x="14382.0" y="3846.0" curvePoint="false"/>
 <arcpath id="002" x="14265.0" y="3902.0" curvePoint="false"/>
 <arcpath id="003" x="14262.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.begin to GKDefend.when.NOT_GKSeeBall" source="GKDefend.begin" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14800.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="14803.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="15072.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="15072.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall" source="NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4736.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="4736.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="17524.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="17524.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="17524.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="17524.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="17524.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="17524.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="17524.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="17524.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="17524.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="17524.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="17524.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="17524.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="17524.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="17524.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="17524.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="17524.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="17524.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="17524.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="17524.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="17524.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="17524.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="17524.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="17524.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="17524.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="17524.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="17524.0" y="1152.0" curvePoint="false"/>
 <arcpath id="028" x="17524.0" y="1096.0" curvePoint="false"/>
 <arcpath id="029" x="17524.0" y="1042.0" curvePoint="false"/>
 <arcpath id="030" x="17524.0" y="986.0" curvePoint="false"/>
 <arcpath id="031" x="17524.0" y="932.0" curvePoint="false"/>
 <arcpath id="032" x="17524.0" y="876.0" curvePoint="false"/>
 <arcpath id="033" x="17524.0" y="822.0" curvePoint="false"/>
 <arcpath id="034" x="15075.0" y="766.0" curvePoint="false"/>
 <arcpath id="035" x="15072.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to GKDefend.when.NOT_GKSeeBall.held" source="GKDefend.when.NOT_GKSeeBall" target="GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15072.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="15069.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="13502.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="13502.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall to NOT_GKSeeBall" source="GKDefend.when.NOT_GKSeeBall" target="NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15072.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="15075.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="17524.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="17524.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="17524.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="17524.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="17524.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="17524.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="17524.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="17524.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="17524.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="17524.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="17524.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="17524.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="17524.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="17524.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="17524.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="17524.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="17524.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="17524.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="17524.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="17524.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="17524.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="17524.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="17524.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="17524.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="17524.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="17524.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="17524.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="17524.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="17524.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="17524.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="17524.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="17524.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="4736.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="4736.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.when.NOT_GKSeeBall.held to GKDefend.start.Go2HomePosition" source="GKDefend.when.NOT_GKSeeBall.held" target="GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13502.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="13502.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="13502.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="13502.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to action.Go2HomePosition" source="GKDefend.start.Go2HomePosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13502.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="13505.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="14004.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="14004.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="14004.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="14004.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="14104.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="14104.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="14626.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="14626.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="14605.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="14605.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="14605.0" y="1540.0" curvePoint="false"/>
 <arcpath id="013" x="13019.0" y="1540.0" curvePoint="false"/>
 <arcpath id="014" x="13019.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="13019.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="13098.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="13098.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="13098.0" y="1764.0" curvePoint="false"/>
 <arcpath id="019" x="13662.0" y="1764.0" curvePoint="false"/>
 <arcpath id="020" x="13662.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="13662.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.start.Go2HomePosition to GKDefend.Go2HomePosition.running" source="GKDefend.start.Go2HomePosition" target="GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13502.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="13499.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="12282.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="12282.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to GKDefend.stop.Go2HomePosition" source="action.Go2HomePosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13662.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="13659.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="13497.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="13494.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.Go2HomePosition.running to GKDefend.stop.Go2HomePosition" source="GKDefend.Go2HomePosition.running" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12282.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="12282.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="12264.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="12264.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="12264.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="12264.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="12564.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="12564.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="12564.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="12564.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="12999.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="12999.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="13078.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="13078.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="13525.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="13525.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="13491.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="13494.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to GKDefend.stop.Go2HomePosition" source="GKInPosition" target="GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2983.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="2980.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="13491.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="13494.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKDefend.end" source="GKDefend.stop.Go2HomePosition" target="GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13494.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13497.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="12524.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="12524.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="12524.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="12524.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="12524.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="12524.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="12524.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="12524.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="12524.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="12524.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="12524.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="12524.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="13184.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="13184.0" y="2746.0" curvePoint="false"/>
 <arcpath id="016" x="13184.0" y="2802.0" curvePoint="false"/>
 <arcpath id="017" x="13184.0" y="2856.0" curvePoint="false"/>
 <arcpath id="018" x="13184.0" y="2912.0" curvePoint="false"/>
 <arcpath id="019" x="13184.0" y="2966.0" curvePoint="false"/>
 <arcpath id="020" x="13184.0" y="3022.0" curvePoint="false"/>
 <arcpath id="021" x="13184.0" y="3076.0" curvePoint="false"/>
 <arcpath id="022" x="13184.0" y="3132.0" curvePoint="false"/>
 <arcpath id="023" x="13184.0" y="3186.0" curvePoint="false"/>
 <arcpath id="024" x="13184.0" y="3242.0" curvePoint="false"/>
 <arcpath id="025" x="13184.0" y="3296.0" curvePoint="false"/>
 <arcpath id="026" x="13184.0" y="3352.0" curvePoint="false"/>
 <arcpath id="027" x="13184.0" y="3406.0" curvePoint="false"/>
 <arcpath id="028" x="13184.0" y="3462.0" curvePoint="false"/>
 <arcpath id="029" x="13184.0" y="3516.0" curvePoint="false"/>
 <arcpath id="030" x="13184.0" y="3572.0" curvePoint="false"/>
 <arcpath id="031" x="13184.0" y="3626.0" curvePoint="false"/>
 <arcpath id="032" x="13184.0" y="3682.0" curvePoint="false"/>
 <arcpath id="033" x="13184.0" y="3736.0" curvePoint="false"/>
 <arcpath id="034" x="13184.0" y="3792.0" curvePoint="false"/>
 <arcpath id="035" x="13184.0" y="3846.0" curvePoint="false"/>
 <arcpath id="036" x="14259.0" y="3902.0" curvePoint="false"/>
 <arcpath id="037" x="14262.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.stop.Go2HomePosition to GKInPosition" source="GKDefend.stop.Go2HomePosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13494.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="13491.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2980.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2983.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.end to GKDefend.finish" source="GKDefend.end" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14262.0" y="3925.0" curvePoint="false"/>
 <arcpath id="001" x="14262.0" y="3956.0" curvePoint="false"/>
 <arcpath id="002" x="14145.0" y="4012.0" curvePoint="false"/>
 <arcpath id="003" x="14142.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="task.GKDefend to GKDefend.finish" source="task.GKDefend" target="GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11742.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11742.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11724.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11724.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="11724.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="11724.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="11724.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="11724.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="11724.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="11724.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="11724.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="11724.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="11724.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="11724.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="11724.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="11724.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="11724.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="11724.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="11724.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="11724.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="11724.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="11724.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="11724.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="11724.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="11724.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="11724.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="11724.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="11724.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="11724.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="11724.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="11724.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="11724.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="11724.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="11724.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="11724.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="11724.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="11784.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="11784.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="13044.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="13044.0" y="2746.0" curvePoint="false"/>
 <arcpath id="040" x="13044.0" y="2802.0" curvePoint="false"/>
 <arcpath id="041" x="13044.0" y="2856.0" curvePoint="false"/>
 <arcpath id="042" x="13044.0" y="2912.0" curvePoint="false"/>
 <arcpath id="043" x="13044.0" y="2966.0" curvePoint="false"/>
 <arcpath id="044" x="13044.0" y="3022.0" curvePoint="false"/>
 <arcpath id="045" x="13044.0" y="3076.0" curvePoint="false"/>
 <arcpath id="046" x="13044.0" y="3132.0" curvePoint="false"/>
 <arcpath id="047" x="13044.0" y="3186.0" curvePoint="false"/>
 <arcpath id="048" x="13044.0" y="3242.0" curvePoint="false"/>
 <arcpath id="049" x="13044.0" y="3296.0" curvePoint="false"/>
 <arcpath id="050" x="13044.0" y="3352.0" curvePoint="false"/>
 <arcpath id="051" x="13044.0" y="3406.0" curvePoint="false"/>
 <arcpath id="052" x="13044.0" y="3462.0" curvePoint="false"/>
 <arcpath id="053" x="13044.0" y="3516.0" curvePoint="false"/>
 <arcpath id="054" x="13044.0" y="3572.0" curvePoint="false"/>
 <arcpath id="055" x="13044.0" y="3626.0" curvePoint="false"/>
 <arcpath id="056" x="13044.0" y="3682.0" curvePoint="false"/>
 <arcpath id="057" x="13044.0" y="3736.0" curvePoint="false"/>
 <arcpath id="058" x="13044.0" y="3792.0" curvePoint="false"/>
 <arcpath id="059" x="13044.0" y="3846.0" curvePoint="false"/>
 <arcpath id="060" x="13044.0" y="3902.0" curvePoint="false"/>
 <arcpath id="061" x="13044.0" y="3956.0" curvePoint="false"/>
 <arcpath id="062" x="14139.0" y="4012.0" curvePoint="false"/>
 <arcpath id="063" x="14142.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="GKDefend.finish to GKTask.loop" source="GKDefend.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14142.0" y="4035.0" curvePoint="false"/>
 <arcpath id="001" x="14142.0" y="4066.0" curvePoint="false"/>
 <arcpath id="002" x="14139.0" y="4122.0" curvePoint="false"/>
 <arcpath id="003" x="14142.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.begin to GKTask.when.GKHasBall" source="GKTask.begin" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14622.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="14616.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="11864.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="11864.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="11942.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="11942.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to GKTask.when.GKHasBall" source="GKHasBall" target="GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2743.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2745.4" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2745.4" y="2872.0" curvePoint="false"/>
 <arcpath id="003" x="13384.0" y="2872.0" curvePoint="false"/>
 <arcpath id="004" x="13384.0" y="2856.0" curvePoint="false"/>
 <arcpath id="005" x="13384.0" y="2802.0" curvePoint="false"/>
 <arcpath id="006" x="13384.0" y="2746.0" curvePoint="false"/>
 <arcpath id="007" x="13384.0" y="2692.0" curvePoint="false"/>
 <arcpath id="008" x="12724.0" y="2636.0" curvePoint="false"/>
 <arcpath id="009" x="12724.0" y="2582.0" curvePoint="false"/>
 <arcpath id="010" x="12724.0" y="2526.0" curvePoint="false"/>
 <arcpath id="011" x="12724.0" y="2472.0" curvePoint="false"/>
 <arcpath id="012" x="12724.0" y="2416.0" curvePoint="false"/>
 <arcpath id="013" x="12724.0" y="2362.0" curvePoint="false"/>
 <arcpath id="014" x="12724.0" y="2306.0" curvePoint="false"/>
 <arcpath id="015" x="12724.0" y="2252.0" curvePoint="false"/>
 <arcpath id="016" x="12724.0" y="2196.0" curvePoint="false"/>
 <arcpath id="017" x="12724.0" y="2142.0" curvePoint="false"/>
 <arcpath id="018" x="12724.0" y="2086.0" curvePoint="false"/>
 <arcpath id="019" x="12724.0" y="2032.0" curvePoint="false"/>
 <arcpath id="020" x="12164.0" y="1976.0" curvePoint="false"/>
 <arcpath id="021" x="12164.0" y="1922.0" curvePoint="false"/>
 <arcpath id="022" x="12164.0" y="1866.0" curvePoint="false"/>
 <arcpath id="023" x="12164.0" y="1812.0" curvePoint="false"/>
 <arcpath id="024" x="12164.0" y="1756.0" curvePoint="false"/>
 <arcpath id="025" x="12164.0" y="1702.0" curvePoint="false"/>
 <arcpath id="026" x="12164.0" y="1646.0" curvePoint="false"/>
 <arcpath id="027" x="12164.0" y="1592.0" curvePoint="false"/>
 <arcpath id="028" x="12164.0" y="1536.0" curvePoint="false"/>
 <arcpath id="029" x="12164.0" y="1482.0" curvePoint="false"/>
 <arcpath id="030" x="12164.0" y="1426.0" curvePoint="false"/>
 <arcpath id="031" x="12164.0" y="1372.0" curvePoint="false"/>
 <arcpath id="032" x="12164.0" y="1316.0" curvePoint="false"/>
 <arcpath id="033" x="12164.0" y="1262.0" curvePoint="false"/>
 <arcpath id="034" x="12164.0" y="1206.0" curvePoint="false"/>
 <arcpath id="035" x="12164.0" y="1152.0" curvePoint="false"/>
 <arcpath id="036" x="12239.0" y="1096.0" curvePoint="false"/>
 <arcpath id="037" x="12239.0" y="1042.0" curvePoint="false"/>
 <arcpath id="038" x="11804.0" y="986.0" curvePoint="false"/>
 <arcpath id="039" x="11804.0" y="932.0" curvePoint="false"/>
 <arcpath id="040" x="11804.0" y="876.0" curvePoint="false"/>
 <arcpath id="041" x="11804.0" y="822.0" curvePoint="false"/>
 <arcpath id="042" x="11804.0" y="766.0" curvePoint="false"/>
 <arcpath id="043" x="11804.0" y="712.0" curvePoint="false"/>
 <arcpath id="044" x="11863.0" y="656.0" curvePoint="false"/>
 <arcpath id="045" x="11863.0" y="602.0" curvePoint="false"/>
 <arcpath id="046" x="11664.0" y="546.0" curvePoint="false"/>
 <arcpath id="047" x="11664.0" y="492.0" curvePoint="false"/>
 <arcpath id="048" x="11664.0" y="436.0" curvePoint="false"/>
 <arcpath id="049" x="11664.0" y="382.0" curvePoint="false"/>
 <arcpath id="050" x="11939.0" y="326.0" curvePoint="false"/>
 <arcpath id="051" x="11942.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKTask.when.GKHasBall.held" source="GKTask.when.GKHasBall" target="GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11942.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11945.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="14880.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="14880.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall to GKHasBall" source="GKTask.when.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11942.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="11939.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="11664.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="11664.0" y="436.0" curvePoint="false"/>
 <arcpath id="004" x="11664.0" y="492.0" curvePoint="false"/>
 <arcpath id="005" x="11664.0" y="546.0" curvePoint="false"/>
 <arcpath id="006" x="11863.0" y="602.0" curvePoint="false"/>
 <arcpath id="007" x="11863.0" y="656.0" curvePoint="false"/>
 <arcpath id="008" x="11804.0" y="712.0" curvePoint="false"/>
 <arcpath id="009" x="11804.0" y="766.0" curvePoint="false"/>
 <arcpath id="010" x="11804.0" y="822.0" curvePoint="false"/>
 <arcpath id="011" x="11804.0" y="876.0" curvePoint="false"/>
 <arcpath id="012" x="11804.0" y="932.0" curvePoint="false"/>
 <arcpath id="013" x="11804.0" y="986.0" curvePoint="false"/>
 <arcpath id="014" x="12239.0" y="1042.0" curvePoint="false"/>
 <arcpath id="015" x="12239.0" y="1096.0" curvePoint="false"/>
 <arcpath id="016" x="12164.0" y="1152.0" curvePoint="false"/>
 <arcpath id="017" x="12164.0" y="1206.0" curvePoint="false"/>
 <arcpath id="018" x="12164.0" y="1262.0" curvePoint="false"/>
 <arcpath id="019" x="12164.0" y="1316.0" curvePoint="false"/>
 <arcpath id="020" x="12164.0" y="1372.0" curvePoint="false"/>
 <arcpath id="021" x="12164.0" y="1426.0" curvePoint="false"/>
 <arcpath id="022" x="12164.0" y="1482.0" curvePoint="false"/>
 <arcpath id="023" x="12164.0" y="1536.0" curvePoint="false"/>
 <arcpath id="024" x="12164.0" y="1592.0" curvePoint="false"/>
 <arcpath id="025" x="12164.0" y="1646.0" curvePoint="false"/>
 <arcpath id="026" x="12164.0" y="1702.0" curvePoint="false"/>
 <arcpath id="027" x="12164.0" y="1756.0" curvePoint="false"/>
 <arcpath id="028" x="12164.0" y="1812.0" curvePoint="false"/>
 <arcpath id="029" x="12164.0" y="1866.0" curvePoint="false"/>
 <arcpath id="030" x="12164.0" y="1922.0" curvePoint="false"/>
 <arcpath id="031" x="12164.0" y="1976.0" curvePoint="false"/>
 <arcpath id="032" x="12724.0" y="2032.0" curvePoint="false"/>
 <arcpath id="033" x="12724.0" y="2086.0" curvePoint="false"/>
 <arcpath id="034" x="12724.0" y="2142.0" curvePoint="false"/>
 <arcpath id="035" x="12724.0" y="2196.0" curvePoint="false"/>
 <arcpath id="036" x="12724.0" y="2252.0" curvePoint="false"/>
 <arcpath id="037" x="12724.0" y="2306.0" curvePoint="false"/>
 <arcpath id="038" x="12724.0" y="2362.0" curvePoint="false"/>
 <arcpath id="039" x="12724.0" y="2416.0" curvePoint="false"/>
 <arcpath id="040" x="12724.0" y="2472.0" curvePoint="false"/>
 <arcpath id="041" x="12724.0" y="2526.0" curvePoint="false"/>
 <arcpath id="042" x="12724.0" y="2582.0" curvePoint="false"/>
 <arcpath id="043" x="12724.0" y="2636.0" curvePoint="false"/>
 <arcpath id="044" x="13384.0" y="2692.0" curvePoint="false"/>
 <arcpath id="045" x="13384.0" y="2746.0" curvePoint="false"/>
 <arcpath id="046" x="13384.0" y="2802.0" curvePoint="false"/>
 <arcpath id="047" x="13384.0" y="2856.0" curvePoint="false"/>
 <arcpath id="048" x="13384.0" y="2872.0" curvePoint="false"/>
 <arcpath id="049" x="2745.4" y="2872.0" curvePoint="false"/>
 <arcpath id="050" x="2745.4" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="2743.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="GKTask.when.GKHasBall.held to GKTask.call.DistributeBall2Teammates" source="GKTask.when.GKHasBall.held" target="GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14880.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="14880.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="14810.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="14810.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to task.DistributeBall2Teammates" source="GKTask.call.DistributeBall2Teammates" target="task.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14810.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="14807.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="11891.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="11891.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.DistributeBall2Teammates to DistributeBall2Teammates.begin" source="GKTask.call.DistributeBall2Teammates" target="DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14810.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="14813.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="14542.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="14542.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.begin to DistributeBall2Teammates.start.KickBall" source="DistributeBall2Teammates.begin" target="DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14542.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="14542.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="14751.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="14751.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to action.KickBall" source="DistributeBall2Teammates.start.KickBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14751.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="14754.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="15143.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="15143.0" y="876.0" curvePoint="false"/>
 <arcpath id="004" x="14832.0" y="932.0" curvePoint="false"/>
 <arcpath id="005" x="14832.0" y="986.0" curvePoint="false"/>
 <arcpath id="006" x="14124.0" y="1042.0" curvePoint="false"/>
 <arcpath id="007" x="14124.0" y="1096.0" curvePoint="false"/>
 <arcpath id="008" x="14124.0" y="1152.0" curvePoint="false"/>
 <arcpath id="009" x="14124.0" y="1206.0" curvePoint="false"/>
 <arcpath id="010" x="14364.0" y="1262.0" curvePoint="false"/>
 <arcpath id="011" x="14364.0" y="1316.0" curvePoint="false"/>
 <arcpath id="012" x="14974.0" y="1372.0" curvePoint="false"/>
 <arcpath id="013" x="14974.0" y="1426.0" curvePoint="false"/>
 <arcpath id="014" x="15232.0" y="1482.0" curvePoint="false"/>
 <arcpath id="015" x="15232.0" y="1536.0" curvePoint="false"/>
 <arcpath id="016" x="14924.0" y="1592.0" curvePoint="false"/>
 <arcpath id="017" x="14924.0" y="1646.0" curvePoint="false"/>
 <arcpath id="018" x="14178.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="14178.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="14084.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="14084.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="14664.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="14664.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="14844.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="14844.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="14844.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="14844.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="14659.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="14659.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="14857.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="14857.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="15056.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="15056.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="15044.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="15044.0" y="2636.0" curvePoint="false"/>
 <arcpath id="036" x="14825.0" y="2692.0" curvePoint="false"/>
 <arcpath id="037" x="14822.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.start.KickBall to DistributeBall2Teammates.KickBall.running" source="DistributeBall2Teammates.start.KickBall" target="DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14751.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="14748.0" y="766.0" curvePoint="false"/>
 <arcpath id="002" x="14826.0" y="822.0" curvePoint="false"/>
 <arcpath id="003" x="14826.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to DistributeBall2Teammates.stop.KickBall" source="action.KickBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14822.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="14822.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="14705.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="14702.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.KickBall.running to DistributeBall2Teammates.stop.KickBall" source="DistributeBall2Teammates.KickBall.running" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14826.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="14826.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="14822.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="14822.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="14064.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="14064.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="14064.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="14064.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="14284.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="14284.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="14964.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="14964.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="14943.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="14943.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="14593.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="14593.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="13664.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="13664.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="14044.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="14044.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="14624.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="14624.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="14804.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="14804.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="14814.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="14814.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="14649.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="14649.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="14541.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="14541.0" y="2416.0" curvePoint="false"/>
 <arcpath id="030" x="14684.0" y="2472.0" curvePoint="false"/>
 <arcpath id="031" x="14684.0" y="2526.0" curvePoint="false"/>
 <arcpath id="032" x="14884.0" y="2582.0" curvePoint="false"/>
 <arcpath id="033" x="14884.0" y="2636.0" curvePoint="false"/>
 <arcpath id="034" x="14744.0" y="2692.0" curvePoint="false"/>
 <arcpath id="035" x="14744.0" y="2746.0" curvePoint="false"/>
 <arcpath id="036" x="14699.0" y="2802.0" curvePoint="false"/>
 <arcpath id="037" x="14702.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to DistributeBall2Teammates.stop.KickBall" source="NOT_GKHasBall" target="DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2854.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="2864.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="14699.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="14702.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to DistributeBall2Teammates.end" source="DistributeBall2Teammates.stop.KickBall" target="DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14702.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14705.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="14224.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="14224.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="14142.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="14142.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.stop.KickBall to NOT_GKHasBall" source="DistributeBall2Teammates.stop.KickBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14702.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="14699.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="2864.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="2854.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.end to DistributeBall2Teammates.finish" source="DistributeBall2Teammates.end" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14142.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="14142.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="14125.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="14122.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="task.DistributeBall2Teammates to DistributeBall2Teammates.finish" source="task.DistributeBall2Teammates" target="DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11891.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="11891.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="11844.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="11844.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="11844.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="11844.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="11844.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="11844.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="12249.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="12249.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="12204.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="12204.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="12204.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="12204.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="12204.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="12204.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="12204.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="12204.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="12204.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="12204.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="12204.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="12204.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="12204.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="12204.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="12204.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="12204.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="12764.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="12764.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="12764.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="12764.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="12764.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="12764.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="12764.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="12764.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="12764.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="12764.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="12764.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="12764.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="13424.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="13424.0" y="2746.0" curvePoint="false"/>
 <arcpath id="040" x="13424.0" y="2802.0" curvePoint="false"/>
 <arcpath id="041" x="13424.0" y="2856.0" curvePoint="false"/>
 <arcpath id="042" x="14184.0" y="2912.0" curvePoint="false"/>
 <arcpath id="043" x="14184.0" y="2966.0" curvePoint="false"/>
 <arcpath id="044" x="14084.0" y="3022.0" curvePoint="false"/>
 <arcpath id="045" x="14084.0" y="3076.0" curvePoint="false"/>
 <arcpath id="046" x="14119.0" y="3132.0" curvePoint="false"/>
 <arcpath id="047" x="14122.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="DistributeBall2Teammates.finish to GKTask.loop" source="DistributeBall2Teammates.finish" target="GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14122.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="14122.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="14104.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="14104.0" y="3296.0" curvePoint="false"/>
 <arcpath id="004" x="14104.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="14104.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="14104.0" y="3462.0" curvePoint="false"/>
 <arcpath id="007" x="14104.0" y="3516.0" curvePoint="false"/>
 <arcpath id="008" x="14604.0" y="3572.0" curvePoint="false"/>
 <arcpath id="009" x="14604.0" y="3626.0" curvePoint="false"/>
 <arcpath id="010" x="14562.0" y="3682.0" curvePoint="false"/>
 <arcpath id="011" x="14562.0" y="3736.0" curvePoint="false"/>
 <arcpath id="012" x="14573.0" y="3792.0" curvePoint="false"/>
 <arcpath id="013" x="14573.0" y="3846.0" curvePoint="false"/>
 <arcpath id="014" x="14444.0" y="3902.0" curvePoint="false"/>
 <arcpath id="015" x="14444.0" y="3956.0" curvePoint="false"/>
 <arcpath id="016" x="14444.0" y="4012.0" curvePoint="false"/>
 <arcpath id="017" x="14444.0" y="4066.0" curvePoint="false"/>
 <arcpath id="018" x="14145.0" y="4122.0" curvePoint="false"/>
 <arcpath id="019" x="14142.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.exit" source="GKTask.loop" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14142.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="14139.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="14062.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="14062.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GameOver to GKTask.loop.exit" source="GameOver" target="GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3043.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="3046.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="14059.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="14062.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GKTask.after.loop" source="GKTask.loop.exit" target="GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14062.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="14065.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="13904.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="13904.0" y="4396.0" curvePoint="false"/>
 <arcpath id="004" x="13922.0" y="4452.0" curvePoint="false"/>
 <arcpath id="005" x="13922.0" y="4475.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.exit to GameOver" source="GKTask.loop.exit" target="GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14062.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="14059.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="3046.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="3043.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop to GKTask.loop.again" source="GKTask.loop" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14142.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="14145.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="14439.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="14442.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="NOT_GameOver to GKTask.loop.again" source="NOT_GameOver" target="GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3147.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="3150.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="14442.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="14442.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to GKTask.begin" source="GKTask.loop.again" target="GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14442.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="14445.0" y="4232.0" curvePoint="false"/>
 <arcpath id="002" x="17554.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="17554.0" y="4122.0" curvePoint="false"/>
 <arcpath id="004" x="17554.0" y="4066.0" curvePoint="false"/>
 <arcpath id="005" x="17554.0" y="4012.0" curvePoint="false"/>
 <arcpath id="006" x="17554.0" y="3956.0" curvePoint="false"/>
 <arcpath id="007" x="17554.0" y="3902.0" curvePoint="false"/>
 <arcpath id="008" x="17554.0" y="3846.0" curvePoint="false"/>
 <arcpath id="009" x="17554.0" y="3792.0" curvePoint="false"/>
 <arcpath id="010" x="17554.0" y="3736.0" curvePoint="false"/>
 <arcpath id="011" x="17554.0" y="3682.0" curvePoint="false"/>
 <arcpath id="012" x="17554.0" y="3626.0" curvePoint="false"/>
 <arcpath id="013" x="17554.0" y="3572.0" curvePoint="false"/>
 <arcpath id="014" x="17554.0" y="3516.0" curvePoint="false"/>
 <arcpath id="015" x="17554.0" y="3462.0" curvePoint="false"/>
 <arcpath id="016" x="17554.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="17554.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="17554.0" y="3296.0" curvePoint="false"/>
 <arcpath id="019" x="17554.0" y="3242.0" curvePoint="false"/>
 <arcpath id="020" x="17554.0" y="3186.0" curvePoint="false"/>
 <arcpath id="021" x="17554.0" y="3132.0" curvePoint="false"/>
 <arcpath id="022" x="17554.0" y="3076.0" curvePoint="false"/>
 <arcpath id="023" x="17554.0" y="3022.0" curvePoint="false"/>
 <arcpath id="024" x="17554.0" y="2966.0" curvePoint="false"/>
 <arcpath id="025" x="17554.0" y="2912.0" curvePoint="false"/>
 <arcpath id="026" x="17554.0" y="2856.0" curvePoint="false"/>
 <arcpath id="027" x="17554.0" y="2802.0" curvePoint="false"/>
 <arcpath id="028" x="17554.0" y="2746.0" curvePoint="false"/>
 <arcpath id="029" x="17554.0" y="2692.0" curvePoint="false"/>
 <arcpath id="030" x="17554.0" y="2636.0" curvePoint="false"/>
 <arcpath id="031" x="17554.0" y="2582.0" curvePoint="false"/>
 <arcpath id="032" x="17554.0" y="2526.0" curvePoint="false"/>
 <arcpath id="033" x="17554.0" y="2472.0" curvePoint="false"/>
 <arcpath id="034" x="17554.0" y="2416.0" curvePoint="false"/>
 <arcpath id="035" x="17554.0" y="2362.0" curvePoint="false"/>
 <arcpath id="036" x="17554.0" y="2306.0" curvePoint="false"/>
 <arcpath id="037" x="17554.0" y="2252.0" curvePoint="false"/>
 <arcpath id="038" x="17554.0" y="2196.0" curvePoint="false"/>
 <arcpath id="039" x="17554.0" y="2142.0" curvePoint="false"/>
 <arcpath id="040" x="17554.0" y="2086.0" curvePoint="false"/>
 <arcpath id="041" x="17554.0" y="2032.0" curvePoint="false"/>
 <arcpath id="042" x="17554.0" y="1976.0" curvePoint="false"/>
 <arcpath id="043" x="17554.0" y="1922.0" curvePoint="false"/>
 <arcpath id="044" x="17554.0" y="1866.0" curvePoint="false"/>
 <arcpath id="045" x="17554.0" y="1812.0" curvePoint="false"/>
 <arcpath id="046" x="17554.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="17554.0" y="1702.0" curvePoint="false"/>
 <arcpath id="048" x="17554.0" y="1646.0" curvePoint="false"/>
 <arcpath id="049" x="17554.0" y="1592.0" curvePoint="false"/>
 <arcpath id="050" x="17554.0" y="1536.0" curvePoint="false"/>
 <arcpath id="051" x="17554.0" y="1482.0" curvePoint="false"/>
 <arcpath id="052" x="17554.0" y="1426.0" curvePoint="false"/>
 <arcpath id="053" x="17554.0" y="1372.0" curvePoint="false"/>
 <arcpath id="054" x="17554.0" y="1316.0" curvePoint="false"/>
 <arcpath id="055" x="17554.0" y="1262.0" curvePoint="false"/>
 <arcpath id="056" x="17554.0" y="1206.0" curvePoint="false"/>
 <arcpath id="057" x="17554.0" y="1152.0" curvePoint="false"/>
 <arcpath id="058" x="17554.0" y="1096.0" curvePoint="false"/>
 <arcpath id="059" x="17554.0" y="1042.0" curvePoint="false"/>
 <arcpath id="060" x="17554.0" y="986.0" curvePoint="false"/>
 <arcpath id="061" x="17554.0" y="932.0" curvePoint="false"/>
 <arcpath id="062" x="17554.0" y="876.0" curvePoint="false"/>
 <arcpath id="063" x="17554.0" y="822.0" curvePoint="false"/>
 <arcpath id="064" x="17554.0" y="766.0" curvePoint="false"/>
 <arcpath id="065" x="17554.0" y="712.0" curvePoint="false"/>
 <arcpath id="066" x="17554.0" y="656.0" curvePoint="false"/>
 <arcpath id="067" x="17554.0" y="602.0" curvePoint="false"/>
 <arcpath id="068" x="17554.0" y="546.0" curvePoint="false"/>
 <arcpath id="069" x="17554.0" y="492.0" curvePoint="false"/>
 <arcpath id="070" x="17554.0" y="436.0" curvePoint="false"/>
 <arcpath id="071" x="17554.0" y="382.0" curvePoint="false"/>
 <arcpath id="072" x="17554.0" y="326.0" curvePoint="false"/>
 <arcpath id="073" x="17554.0" y="272.0" curvePoint="false"/>
 <arcpath id="074" x="17554.0" y="216.0" curvePoint="false"/>
 <arcpath id="075" x="17554.0" y="162.0" curvePoint="false"/>
 <arcpath id="076" x="14628.0" y="106.0" curvePoint="false"/>
 <arcpath id="077" x="14622.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GKTask.loop.again to NOT_GameOver" source="GKTask.loop.again" target="NOT_GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14442.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="14442.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="3150.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="3147.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="GKTask.after.loop to GKTask.call.GKStop" source="GKTask.after.loop" target="GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13922.0" y="4475.0" curvePoint="false"/>
 <arcpath id="001" x="13922.0" y="4506.0" curvePoint="false"/>
 <arcpath id="002" x="13922.0" y="4562.0" curvePoint="false"/>
 <arcpath id="003" x="13922.0" y="4585.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to task.GKStop" source="GKTask.call.GKStop" target="task.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13922.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="13919.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="11382.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="11382.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKTask.call.GKStop to GKStop.begin" source="GKTask.call.GKStop" target="GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13922.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="13925.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="13962.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="13962.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="GKStop.begin to GKStop.start.StopGK" source="GKStop.begin" target="GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13962.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="13962.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="13962.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="13962.0" y="4805.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to action.StopGK" source="GKStop.start.StopGK" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13962.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="13965.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="14022.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="14022.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="GKStop.start.StopGK to GKStop.StopGK.running" source="GKStop.start.StopGK" target="GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13962.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="13959.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="11422.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="11422.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to GKStop.stop.StopGK" source="action.StopGK" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="14022.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="14025.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="13965.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="13962.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.StopGK.running to GKStop.stop.StopGK" source="GKStop.StopGK.running" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11422.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="11422.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="13959.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="13962.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStopped to GKStop.stop.StopGK" source="GKStopped" target="GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2643.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="2649.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="13959.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="13962.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStop.end" source="GKStop.stop.StopGK" target="GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13962.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="13965.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="13944.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="13944.0" y="5166.0" curvePoint="false"/>
 <arcpath id="004" x="13962.0" y="5222.0" curvePoint="false"/>
 <arcpath id="005" x="13962.0" y="5245.0" curvePoint="false"/>
</arc>
<arc id="GKStop.stop.StopGK to GKStopped" source="GKStop.stop.StopGK" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13962.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="13959.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="2649.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="2643.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="GKStop.end to GKStop.finish" source="GKStop.end" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13962.0" y="5245.0" curvePoint="false"/>
 <arcpath id="001" x="13962.0" y="5276.0" curvePoint="false"/>
 <arcpath id="002" x="13925.0" y="5332.0" curvePoint="false"/>
 <arcpath id="003" x="13922.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="task.GKStop to GKStop.finish" source="task.GKStop" target="GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11382.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="11382.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="11364.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="11364.0" y="4836.0" curvePoint="false"/>
 <arcpath id="004" x="11364.0" y="4892.0" curvePoint="false"/>
 <arcpath id="005" x="11364.0" y="4946.0" curvePoint="false"/>
 <arcpath id="006" x="11364.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="11364.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="11364.0" y="5112.0" curvePoint="false"/>
 <arcpath id="009" x="11364.0" y="5166.0" curvePoint="false"/>
 <arcpath id="010" x="11364.0" y="5222.0" curvePoint="false"/>
 <arcpath id="011" x="11364.0" y="5276.0" curvePoint="false"/>
 <arcpath id="012" x="13919.0" y="5332.0" curvePoint="false"/>
 <arcpath id="013" x="13922.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="GKStop.finish to GKTask.end" source="GKStop.finish" target="GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13922.0" y="5355.0" curvePoint="false"/>
 <arcpath id="001" x="13922.0" y="5386.0" curvePoint="false"/>
 <arcpath id="002" x="13922.0" y="5442.0" curvePoint="false"/>
 <arcpath id="003" x="13922.0" y="5465.0" curvePoint="false"/>
</arc>
<arc id="GKTask.end to GKTask.finish" source="GKTask.end" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13922.0" y="5465.0" curvePoint="false"/>
 <arcpath id="001" x="13922.0" y="5496.0" curvePoint="false"/>
 <arcpath id="002" x="11345.0" y="5552.0" curvePoint="false"/>
 <arcpath id="003" x="11342.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="task.GKTask to GKTask.finish" source="task.GKTask" target="GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11342.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="11342.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="11324.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="11324.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="11324.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="11324.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="11324.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="11324.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="11324.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="11324.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="11324.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="11324.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="11324.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="11324.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="11324.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="11324.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="11324.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="11324.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="11324.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="11324.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="11324.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="11324.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="11324.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="11324.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="11324.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="11324.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="11324.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="11324.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="11324.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="11324.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="11324.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="11324.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="11324.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="11324.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="11324.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="11324.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="11324.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="11324.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="11324.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="11324.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="11324.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="11324.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="11324.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="11324.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="11324.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="11324.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="11324.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="11324.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="11324.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="11324.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="11324.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="11324.0" y="2856.0" curvePoint="false"/>
 <arcpath id="052" x="11324.0" y="2912.0" curvePoint="false"/>
 <arcpath id="053" x="11324.0" y="2966.0" curvePoint="false"/>
 <arcpath id="054" x="11324.0" y="3022.0" curvePoint="false"/>
 <arcpath id="055" x="11324.0" y="3076.0" curvePoint="false"/>
 <arcpath id="056" x="11324.0" y="3132.0" curvePoint="false"/>
 <arcpath id="057" x="11324.0" y="3186.0" curvePoint="false"/>
 <arcpath id="058" x="11324.0" y="3242.0" curvePoint="false"/>
 <arcpath id="059" x="11324.0" y="3296.0" curvePoint="false"/>
 <arcpath id="060" x="11324.0" y="3352.0" curvePoint="false"/>
 <arcpath id="061" x="11324.0" y="3406.0" curvePoint="false"/>
 <arcpath id="062" x="11324.0" y="3462.0" curvePoint="false"/>
 <arcpath id="063" x="11324.0" y="3516.0" curvePoint="false"/>
 <arcpath id="064" x="11324.0" y="3572.0" curvePoint="false"/>
 <arcpath id="065" x="11324.0" y="3626.0" curvePoint="false"/>
 <arcpath id="066" x="11324.0" y="3682.0" curvePoint="false"/>
 <arcpath id="067" x="11324.0" y="3736.0" curvePoint="false"/>
 <arcpath id="068" x="11324.0" y="3792.0" curvePoint="false"/>
 <arcpath id="069" x="11324.0" y="3846.0" curvePoint="false"/>
 <arcpath id="070" x="11324.0" y="3902.0" curvePoint="false"/>
 <arcpath id="071" x="11324.0" y="3956.0" curvePoint="false"/>
 <arcpath id="072" x="11324.0" y="4012.0" curvePoint="false"/>
 <arcpath id="073" x="11324.0" y="4066.0" curvePoint="false"/>
 <arcpath id="074" x="11324.0" y="4122.0" curvePoint="false"/>
 <arcpath id="075" x="11324.0" y="4176.0" curvePoint="false"/>
 <arcpath id="076" x="11324.0" y="4232.0" curvePoint="false"/>
 <arcpath id="077" x="11324.0" y="4286.0" curvePoint="false"/>
 <arcpath id="078" x="11324.0" y="4342.0" curvePoint="false"/>
 <arcpath id="079" x="11324.0" y="4396.0" curvePoint="false"/>
 <arcpath id="080" x="11324.0" y="4452.0" curvePoint="false"/>
 <arcpath id="081" x="11324.0" y="4506.0" curvePoint="false"/>
 <arcpath id="082" x="11324.0" y="4562.0" curvePoint="false"/>
 <arcpath id="083" x="11324.0" y="4616.0" curvePoint="false"/>
 <arcpath id="084" x="11324.0" y="4672.0" curvePoint="false"/>
 <arcpath id="085" x="11324.0" y="4726.0" curvePoint="false"/>
 <arcpath id="086" x="11324.0" y="4782.0" curvePoint="false"/>
 <arcpath id="087" x="11324.0" y="4836.0" curvePoint="false"/>
 <arcpath id="088" x="11324.0" y="4892.0" curvePoint="false"/>
 <arcpath id="089" x="11324.0" y="4946.0" curvePoint="false"/>
 <arcpath id="090" x="11324.0" y="5002.0" curvePoint="false"/>
 <arcpath id="091" x="11324.0" y="5056.0" curvePoint="false"/>
 <arcpath id="092" x="11324.0" y="5112.0" curvePoint="false"/>
 <arcpath id="093" x="11324.0" y="5166.0" curvePoint="false"/>
 <arcpath id="094" x="11324.0" y="5222.0" curvePoint="false"/>
 <arcpath id="095" x="11324.0" y="5276.0" curvePoint="false"/>
 <arcpath id="096" x="11324.0" y="5332.0" curvePoint="false"/>
 <arcpath id="097" x="11324.0" y="5386.0" curvePoint="false"/>
 <arcpath id="098" x="11324.0" y="5442.0" curvePoint="false"/>
 <arcpath id="099" x="11324.0" y="5496.0" curvePoint="false"/>
 <arcpath id="100" x="11339.0" y="5552.0" curvePoint="false"/>
 <arcpath id="101" x="11342.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="GKTask.finish to plan.done" source="GKTask.finish" target="plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11342.0" y="5575.0" curvePoint="false"/>
 <arcpath id="001" x="11342.0" y="5606.0" curvePoint="false"/>
 <arcpath id="002" x="11342.0" y="5662.0" curvePoint="false"/>
 <arcpath id="003" x="11342.0" y="5685.0" curvePoint="false"/>
</arc>
</net>
</pnml>
